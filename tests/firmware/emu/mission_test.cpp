// Whole autonomous missions on the emulated chips, judged as `ronny
// mission` judges them: the images map the maze, fetch the package and
// deliver it by a shortest path. The same run is the long run of the bus
// (every frame acknowledged), shows the claw's two pulse widths, and
// measures each chip's stack against its painted RAM.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "emu/emulated_mission.hpp"
#include "tests/firmware/emu/report_agreement.hpp"
#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/process_runner.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::emu::test {
namespace {

constexpr SimTime kUs = sim::kMicrosecond;

// The bus-health reports (0xB1) the communication unit sends the PC.
struct HealthReports {
    HealthReports() { ronny_decoder_init(&decoder, RONNY_DIALECT_STANDARD); }
    void feed(const std::vector<uint8_t> &bytes) { ronny_decoder_feed(&decoder, bytes.data(), bytes.size(), &onEvent, this); }
    static void onEvent(void *context, const ronny_event *event)
    {
        if (event->kind == RONNY_EVENT_MESSAGE && event->message.id == RONNY_MSG_BUS_HEALTH)
            static_cast<HealthReports *>(context)->last.push_back(event->message.u.bus_health.dropped_frames);
    }
    ronny_decoder decoder;
    std::vector<uint16_t> last; // dropped_frames of each report
};

TEST(Mission, StraightCorridorOnTheEmulatedChips)
{
    std::unique_ptr<PinRecorder> claw, buzzer;
    HealthReports health;
    EmulatorOptions options;
    const EmulatedMissionRun run =
        runEmulatedMission(loadTestMaze("01-straight.txt"), projectImages(), options, [&](EmulatedRobot &robot) {
            if (!claw) {
                claw = std::make_unique<PinRecorder>(robot.chip(Unit::Control), robot.peripherals(Unit::Control).gpio,
                                                     board::kClawServo);
                buzzer = std::make_unique<PinRecorder>(robot.chip(Unit::Comm), robot.peripherals(Unit::Comm).gpio,
                                                       board::kBuzzer);
            }
            health.feed(robot.pcRead());
        });
    ASSERT_FALSE(run.crash) << run.crash->describe();
    const sim::MissionReport &r = run.report;
    EXPECT_TRUE(r.completed);
    EXPECT_TRUE(r.shortestPathCorrect) << r.rescuePathSquares << " squares driven, " << r.optimalPathSquares << " optimal";
    EXPECT_EQ(r.collisions, 0);
    EXPECT_TRUE(r.packageInGoal);
    EXPECT_EQ(r.squaresExplored, r.squaresDrivable);

    // The bus over the whole mission: every byte of every frame acknowledged.
    EXPECT_GT(run.busTransfers, 500u);
    EXPECT_EQ(run.busIncomplete, 0u);
    EXPECT_EQ(run.decoderErrors, 0u) << "the PC read every relayed frame whole";
    // The units' own count, reported by the communication unit once a second.
    ASSERT_GE(health.last.size(), static_cast<size_t>(sim::seconds(run.emulated)) - 2) << "a report every second";
    EXPECT_EQ(health.last.back(), 0u) << "frames the units lost (given up, refused, overflowed)";

    // The stack: painted at reset, at least 1 KiB never reached.
    for (Unit unit : kUnits) {
        const StackUsage &stack = run.stack[static_cast<size_t>(unit)];
        EXPECT_GE(stack.freeBytes(), 1024) << unitName(unit) << ": " << stack.usedBytes() << " B of stack used";
        EXPECT_GT(stack.usedBytes(), 16) << unitName(unit) << ": the paint must show some use";
    }

    // The claw: OC2A phase-correct at /128, so pulses of 2 * OCR2A * 6.4 us:
    // 960 us open (OCR2A 75) and 1664 us closed (130), 3.264 ms apart.
    ASSERT_TRUE(claw);
    const Waveform wave = measure(*claw, 0, run.emulated);
    std::map<int, int> widths; // rounded to 8 us
    for (SimTime width : wave.highWidths)
        ++widths[static_cast<int>((width + 4 * kUs) / (8 * kUs)) * 8];
    EXPECT_GT(widths[960], 100) << "open";
    EXPECT_GT(widths[1664], 100) << "closed";
    EXPECT_EQ(widths.size(), 2u) << "no other pulse width";
    EXPECT_NEAR(wave.frequencyHz, 306.4, 0.5);

    // The buzzer (siren from the grab to the drop, fanfare at the end):
    // Timer1 phase- and frequency-correct at clk/8 with OCR1A = 100, so
    // pulses of 2 * 100 * 8 / 18.432 MHz = 86.8 us whatever the tone.
    ASSERT_TRUE(buzzer);
    const Waveform tones = measure(*buzzer, 0, run.emulated);
    ASSERT_GT(tones.highWidths.size(), 200u) << "the unit played its tunes";
    // A tone that starts or changes in the middle of a pulse cuts it short.
    size_t full = 0;
    for (SimTime width : tones.highWidths) {
        EXPECT_LT(width, 86806 + 300);
        full += std::abs(static_cast<double>(width) - 86806.0) < 300.0 ? 1 : 0;
    }
    EXPECT_GE(full, tones.highWidths.size() * 99 / 100);
}

TEST(Mission, RonnyMissionEmulatedScoresAsTheSimulatorDoes)
{
    const std::string maze = bundledMaze("08-goal-next-to-start.txt");
    const std::string record = std::string(RONNY_EMU_WORK_DIR) + "/mission-08.ronnyrec";
    const auto emulated = ronny::test::runProcess(
        {RONNY_CLI_PROGRAM, "mission", "--emulated", "--json", "--maze", maze, "--record", record});
    const auto simulated =
        ronny::test::runProcess({RONNY_CLI_PROGRAM, "mission", "--json", "--maze", maze});
    ASSERT_EQ(simulated.exitStatus, 0) << simulated.err;
    EXPECT_EQ(emulated.exitStatus, 0) << emulated.out << emulated.err;
    const nlohmann::json e = lastJsonLine(emulated.out), s = lastJsonLine(simulated.out);
    std::vector<std::string> eKeys, sKeys;
    for (const auto &[key, value] : e.items())
        eKeys.push_back(key);
    for (const auto &[key, value] : s.items())
        sKeys.push_back(key);
    EXPECT_EQ(eKeys, sKeys) << "the same JSON, key for key";
    EXPECT_TRUE(e.at("completed").get<bool>());
    EXPECT_TRUE(e.at("shortest_path_correct").get<bool>());
    EXPECT_EQ(e.at("optimal_path_squares"), s.at("optimal_path_squares"));
    EXPECT_EQ(e.at("collisions").get<int>(), 0);
    EXPECT_TRUE(e.at("package_in_goal").get<bool>());
    // What the PC received, reported by the station's mission logic, agrees
    // with the judge (report_agreement_test.cpp does every maze in the release build).
    expectReportAgrees(record, e, "08-goal-next-to-start");
}

} // namespace
} // namespace ronny::emu::test
