// Our control and communication units against the readings of the 2015
// sensor unit (its rule for the 0x40 distances, modelled in
// sim/readings_2015.hpp: a 16-bit sum that wraps, so far+far reads 32767
// and far+d reads (d-1)/2). On every bundled maze the mission must either
// complete or stop with a reason the station is told (the mission phase
// 0x37 of an abort); a robot that stands still without saying why fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/maze_file.hpp"
#include "sim/mission_report.hpp"
#include "sim/mission_run.hpp"
#include "sim/mission_timeline.hpp"
#include "sim/pc_stream_monitor.hpp"
#include "sim/readings_2015.hpp"
#include "sim/simulation.hpp"
#include "tests/support/maze_files.hpp"

using namespace ronny::sim;

namespace {

// Longer than any pause of a running mission (the claw's moves, a turn's
// settling): standing this long while the mission runs is standing still.
constexpr SimTime kStandingStill = 10 * kSecond;

struct Outcome {
    bool completed = false;
    bool stoppedByRobot = false;     // the control unit ended the mission (done or aborted)
    int lastPhase = -1;              // the last 0x37 the PC received
    int implausibleReports = 0;      // 0x38s the PC received
    bool stoodStill = false;         // no movement for kStandingStill while the mission ran
    double stoodAtS = 0.0;
    std::string state;
    std::string report;
    double endS = 0.0;
};

// The last mission phase byte in what reached the PC.
class PhaseWatch {
public:
    PhaseWatch() { ronny_decoder_init(&decoder_, RONNY_DIALECT_STANDARD); }
    void feed(const std::vector<uint8_t> &bytes)
    {
        ronny_decoder_feed(&decoder_, bytes.data(), bytes.size(), &PhaseWatch::onEvent, this);
    }
    int last() const { return last_; }
    int implausibleReports() const { return implausible_; }

private:
    static void onEvent(void *context, const ronny_event *event)
    {
        auto *watch = static_cast<PhaseWatch *>(context);
        if (event->kind == RONNY_EVENT_MESSAGE && event->message.id == RONNY_MSG_MISSION_PHASE)
            watch->last_ = event->message.u.mission_phase.phase;
        if (event->kind == RONNY_EVENT_MESSAGE && event->message.id == RONNY_MSG_IMPLAUSIBLE_READINGS)
            ++watch->implausible_;
    }
    ronny_decoder decoder_;
    int last_ = -1;
    int implausible_ = 0;
};

Outcome runWith2015Readings(const Maze &maze)
{
    SimulationOptions options;
    options.readings = SensorReadingRule::Original2015;
    Simulation sim(maze, options);
    MissionTimeline timeline;
    PhaseWatch phases;
    Outcome outcome;
    Pose lastPose = sim.world().pose();
    SimTime lastMoved = 0;
    for (;;) {
        sim.step(kMissionSlice);
        if (timeline.pressStartNow(sim.now()))
            sim.pressStart();
        phases.feed(sim.pcRead());
        const Pose &pose = sim.world().pose();
        if (std::hypot(pose.position.x - lastPose.position.x, pose.position.y - lastPose.position.y) > 1.0 ||
            std::abs(pose.heading - lastPose.heading) > 0.01) {
            lastPose = pose;
            lastMoved = sim.now();
        }
        const bool finished = sim.mission().phase() == MissionPhase::Finished || sim.missionStopped();
        if (!finished && sim.now() > kMissionStartDelay && sim.now() - lastMoved > kStandingStill) {
            outcome.stoodStill = true;
            outcome.stoodAtS = seconds(lastMoved);
            break;
        }
        if (timeline.over(sim.now(), finished))
            break;
    }
    outcome.completed = sim.missionReport().completed;
    outcome.report = missionReportJson(sim.missionReport());
    outcome.endS = seconds(sim.now());
    outcome.stoppedByRobot = sim.missionStopped();
    outcome.lastPhase = phases.last();
    outcome.implausibleReports = phases.implausibleReports();
    outcome.state = sim.missionStateName();
    return outcome;
}

} // namespace

TEST(Readings2015, TheRuleWrapsAsTheOriginalSensorUnitDid)
{
    // ADC values of the side sensors' span ends and beyond (the tables:
    // ADC 190 -> 304 mm, 250 -> 217 mm; below 190 too far, above 650 too close).
    Readings2015 rule;
    const uint16_t far[RONNY_IR_COUNT] = {100, 100, 100, 100, 100};
    const uint16_t near[RONNY_IR_COUNT] = {250, 250, 700, 250, 100};
    EXPECT_EQ(rule.add(near)[0], 217 / 2) << "the sample memory starts at 0";
    EXPECT_EQ(rule.add(near)[0], 217);
    EXPECT_EQ(rule.add(far)[0], (217 - 1) / 2) << "far + d wraps to (d - 1) / 2";
    EXPECT_EQ(rule.add(far)[0], 32767) << "far + far";
    EXPECT_EQ(rule.add(near)[2], 0u + (65535u + 0u) / 2u) << "far + close: 65535 / 2";
    EXPECT_EQ(rule.add(near)[2], 0u) << "close + close";
}

TEST(Readings2015, EveryBundledMazeCompletesOrStopsWithAReason)
{
    const std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(RONNY_MAZE_DIR);
    ASSERT_GE(files.size(), 12u);
    int completed = 0, stopped = 0;
    for (const auto &file : files) {
        const auto read = readMazeFile(file.string());
        ASSERT_TRUE(read.maze) << file;
        const Outcome outcome = runWith2015Readings(*read.maze);
        const std::string name = file.filename().string();
        std::printf("%-28s %s, last phase %s, %d implausible_readings reports, state %s\n", name.c_str(),
                    outcome.completed      ? "completed"
                    : outcome.stoodStill   ? "STOOD STILL"
                    : outcome.stoppedByRobot ? "stopped by the robot"
                                           : "ran out of time",
                    ronny_mission_phase_name(static_cast<unsigned>(outcome.lastPhase)), outcome.implausibleReports,
                    outcome.state.c_str());
        std::printf("  at %.1f s: %s\n", outcome.endS, outcome.report.c_str());
        completed += outcome.completed ? 1 : 0;
        stopped += !outcome.completed && outcome.stoppedByRobot ? 1 : 0;
        EXPECT_FALSE(outcome.stoodStill) << name << ": stood still from " << outcome.stoodAtS << " s in state "
                                         << outcome.state;
        if (!outcome.completed) {
            EXPECT_TRUE(outcome.stoppedByRobot) << name << ": neither completed nor stopped";
            // Why: an abort's phase, or the readings it could not use.
            const bool aborted = outcome.lastPhase >= RONNY_PHASE_ABORTED_MANUAL_SWITCH &&
                                 outcome.lastPhase <= RONNY_PHASE_ABORTED_STALL;
            EXPECT_TRUE(aborted || outcome.implausibleReports > 0) << name << ": stopped without a reason";
        }
    }
    std::printf("with the 2015 sensor unit's readings: %d of %zu completed, %d stopped with a reason\n", completed,
                files.size(), stopped);
}

TEST(Readings2015, TheProjectsOwnSensorUnitSendsNothingTheControlUnitRefuses)
{
    // What the rules of control_readings.h are measured against: with the
    // project's sensor unit (the mean of ADC values) no reading is refused.
    for (const char *name : {"03-three-way.txt", "06-loop.txt", "10-full-15x15.txt"}) {
        const auto read = readMazeFile(std::string(RONNY_MAZE_DIR) + "/" + name);
        ASSERT_TRUE(read.maze) << name;
        const MissionRun run = runMission(*read.maze, {});
        PcStreamMonitor stream;
        stream.feed(run.pcStream.data(), run.pcStream.size(), 0);
        EXPECT_TRUE(run.report.success()) << name;
        EXPECT_EQ(stream.countOf(RONNY_MSG_IMPLAUSIBLE_READINGS), 0u) << name;
    }
}
