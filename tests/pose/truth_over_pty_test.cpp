// The pose estimate against the truth as a user meets it: the robot behind a
// pseudo-terminal (`ronny sim --pty`, and `ronny emu --pty`: the real images
// on emulated chips), driven through the scripted manual route and through a
// whole autonomous mission, recorded, and the recording's track exported
// with `ronny export --track`; each row is compared with the true pose the
// program wrote (--truth) at the moment the row's bytes had left the robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/in_process_robot.hpp"
#include "tests/pose/output_file.hpp"
#include "tests/support/manual_route.hpp"
#include "tests/support/pose_truth.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/sanitized_build.hpp"
#include "tests/pose/pty_robot.hpp"

namespace ronny::pose::test {
namespace {

std::string mazePath(const std::string &name) { return std::string(RONNY_MAZE_DIR) + "/" + name; }

std::vector<std::string> robotCommand(const std::string &program, const std::string &maze, const char *mode)
{
    return {RONNY_CLI_PROGRAM, program, "--maze", mazePath(maze), "--mode", mode, "--pty"};
}

// Row by row, as far as the CSV's rounding (0.1 mm, 0.1 degree) allows.
void expectSameRows(const std::vector<TrackRow> &track, const std::vector<TrackRow> &expected)
{
    ASSERT_EQ(track.size(), expected.size());
    for (std::size_t i = 0; i < track.size(); ++i) {
        const Pose &a = track[i].pose;
        const Pose &b = expected[i].pose;
        ASSERT_NEAR(track[i].timeS, expected[i].timeS, 1e-6) << "row " << i;
        ASSERT_NEAR(a.xMm, b.xMm, 0.051) << "row " << i;
        ASSERT_NEAR(a.yMm, b.yMm, 0.051) << "row " << i;
        ASSERT_EQ(a.headingDeg.has_value(), b.headingDeg.has_value()) << "row " << i;
        ASSERT_LE(std::abs(degreesBetween(a.headingDeg.value_or(0), b.headingDeg.value_or(0))), 0.051) << "row " << i;
        ASSERT_EQ(a.positionSource, b.positionSource) << "row " << i;
    }
}

// The recording of the run and its exported track: the rows must be those
// the estimator makes of the same bytes here (the same code), and the
// estimate, fed exactly the bytes the robot had sent by each moment, is
// measured against the truth; the exported track too, where a row counts
// from its record's arrival (a little later than its bytes left).
TrackErrors measureExported(const PtyRobot &robot, const std::vector<TruthSample> &truth, const std::string &name)
{
    const std::string recording = testFile(name + ".ronnyrec");
    robot.writeRecording(recording);
    const ronny::test::ProcessResult exported = ronny::test::runProcess({RONNY_CLI_PROGRAM, "export", recording, "--track"});
    EXPECT_EQ(exported.exitStatus, 0) << exported.err;
    const std::vector<TrackRow> track = parseTrackCsv(exported.out);
    const std::vector<TrackRow> expected = expectedTrack(robot.chunks(), RONNY_DIALECT_STANDARD, true);
    expectSameRows(track, expected);
    const TrackErrors fromCsv = measureTrack(track, robot.chunks(), truth);
    const TrackErrors direct = measureEstimate(robot.chunks(), truth, RONNY_DIALECT_STANDARD, true);
    std::printf("%s: %zu track rows; the estimate: %s\n%s: the exported track by its records' times: %s\n",
                name.c_str(), track.size(), direct.describe().c_str(), name.c_str(), fromCsv.describe().c_str());
    EXPECT_EQ(fromCsv.unknownWhileMoved, 0);
    EXPECT_LE(fromCsv.maxPositionMm, std::max(direct.maxPositionMm, 1.0) * 2);
    return direct;
}

void driveManualOver(const std::string &program, const std::string &name)
{
    PtyRobot robot(robotCommand(program, "01-straight.txt", "manual"), testFile(name + "_truth.csv"));
    ASSERT_TRUE(robot.connected()) << program << " served no pseudo-terminal";
    const RouteResult route = driveManualRoute(robot);
    EXPECT_EQ(robot.stop(), 0);
    ASSERT_TRUE(route.completed) << "the route's move \"" << route.failure << "\" did not end";
    const std::vector<TruthSample> truth = robot.truthSamples();
    ASSERT_FALSE(truth.empty());
    EXPECT_EQ(truth.back().collisions, 0) << "the route touched a wall: the odometry no longer tells the truth";
    const TrackErrors errors = measureExported(robot, truth, name);
    EXPECT_GE(route.seconds, 55.0);
    // A sample every 10 ms of the robot's time (every 20 ms where the
    // emulator runs behind the wall clock).
    EXPECT_GT(errors.samples, 2500);
    EXPECT_EQ(errors.unknownWhileMoved, 0);
    EXPECT_LE(errors.maxPositionMm, kManualPositionMm);
    EXPECT_LE(errors.maxHeadingDeg, kManualHeadingDeg);
}

void runMissionOver(const std::string &program, const std::string &maze, double seconds, const std::string &name)
{
    PtyRobot robot(robotCommand(program, maze, "autonomous"), testFile(name + "_truth.csv"));
    ASSERT_TRUE(robot.connected()) << program << " served no pseudo-terminal";
    robot.pass(seconds); // the start button is pressed when the port opens
    EXPECT_EQ(robot.stop(), 0);
    const std::vector<TruthSample> truth = robot.truthSamples();
    ASSERT_FALSE(truth.empty());
    EXPECT_EQ(truth.back().collisions, 0);
    // The mission ended where it began: in the start area, after driving.
    double farthest = 0;
    for (const TruthSample &sample : truth)
        farthest = std::max(farthest, std::hypot(sample.pose.xMm - truth.front().pose.xMm,
                                                 sample.pose.yMm - truth.front().pose.yMm));
    EXPECT_GT(farthest, 800.0) << "the robot did not drive the mission";
    EXPECT_LT(std::hypot(truth.back().pose.xMm - truth.front().pose.xMm, truth.back().pose.yMm - truth.front().pose.yMm),
              200.0);
    const TrackErrors errors = measureExported(robot, truth, name);
    EXPECT_GT(errors.samples, 1000);
    EXPECT_EQ(errors.unknownWhileMoved, 0);
    EXPECT_LE(errors.maxPositionMm, kMissionPositionMm);
}

TEST(PoseOverPty, ManualRouteOnTheSimulator) { driveManualOver("sim", "pty_sim_manual"); }

TEST(PoseOverPty, MissionOnTheSimulator) { runMissionOver("sim", "04-four-way.txt", 22.0, "pty_sim_mission"); }

#ifdef RONNY_POSE_EMULATOR
// The emulated chips run slower than real time under the sanitizers (a
// minute's drive took three on a busy machine): those runs are the release
// build's (release-check in the test command), as the long mission sets are.
constexpr const char *kReleaseOnly = "sanitizer build: the emulated runs are the release build's";

TEST(PoseOverPty, ManualRouteOnTheEmulatedChips)
{
    if (ronny::test::kSanitizedBuild)
        GTEST_SKIP() << kReleaseOnly;
    driveManualOver("emu", "pty_emu_manual");
}

TEST(PoseOverPty, MissionOnTheEmulatedChips)
{
    if (ronny::test::kSanitizedBuild)
        GTEST_SKIP() << kReleaseOnly;
    runMissionOver("emu", "04-four-way.txt", 22.0, "pty_emu_mission");
}
#endif

} // namespace
} // namespace ronny::pose::test
