// The pose estimate against the simulator's truth, with the simulated robot
// in this process (fast: every bundled maze). The same measurement over a
// pseudo-terminal, through `ronny export --track`, on the simulator and on
// the emulated chips: truth_over_pty_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tests/support/in_process_robot.hpp"
#include "tests/pose/output_file.hpp"
#include "tests/support/manual_route.hpp"
#include "tests/support/pose_truth.hpp"

namespace ronny::pose::test {
namespace {

TEST(PoseAgainstTruth, ManualRouteInProcess)
{
    InProcessRobot robot(bundledMaze("01-straight.txt"), sim::RobotMode::Manual, testFile("manual_in_process.csv"));
    const RouteResult route = driveManualRoute(robot);
    ASSERT_TRUE(route.completed) << "the route's move \"" << route.failure << "\" did not end";
    const std::vector<TruthSample> truth = robot.truthSamples();
    ASSERT_FALSE(truth.empty());
    EXPECT_EQ(truth.back().collisions, 0) << "the route touched a wall: the odometry no longer tells the truth";
    const TrackErrors errors = measureEstimate(robot.chunks(), truth, RONNY_DIALECT_STANDARD, false);
    std::printf("manual route in process, %.1f s: %s\n", route.seconds, errors.describe().c_str());
    EXPECT_GE(route.seconds, 55.0);
    EXPECT_GT(errors.samples, 5000);
    EXPECT_EQ(errors.unknownWhileMoved, 0);
    EXPECT_LE(errors.maxPositionMm, kManualPositionMm);
    EXPECT_LE(errors.maxHeadingDeg, kManualHeadingDeg);
}

class MissionAgainstTruth : public ::testing::TestWithParam<const char *> {};

TEST_P(MissionAgainstTruth, StaysWithinHalfASquare)
{
    const std::string maze = GetParam();
    const MissionTruth mission = runMissionInProcess(bundledMaze(maze), testFile("mission_" + maze + ".csv"));
    ASSERT_TRUE(mission.stopped) << maze << ": the mission did not end";
    const TrackErrors errors = measureEstimate(mission.chunks, mission.truth, RONNY_DIALECT_STANDARD, false);
    std::printf("mission %s: %s\n", maze.c_str(), errors.describe().c_str());
    EXPECT_EQ(errors.unknownWhileMoved, 0);
    EXPECT_GT(errors.samples, 500);
    EXPECT_LE(errors.maxPositionMm, kMissionPositionMm);
}

INSTANTIATE_TEST_SUITE_P(BundledMazes, MissionAgainstTruth,
                         ::testing::Values("01-straight.txt", "02-turns.txt", "03-three-way.txt", "04-four-way.txt",
                                           "05-dead-ends.txt", "06-loop.txt", "07-loop-replan.txt",
                                           "08-goal-next-to-start.txt", "09-goal-far.txt", "10-full-15x15.txt",
                                           "11-start-east.txt", "12-start-north.txt", "13-start-west.txt"),
                         [](const ::testing::TestParamInfo<const char *> &info) {
                             std::string name = info.param;
                             name = name.substr(0, name.find('.'));
                             for (char &c : name)
                                 c = c == '-' ? '_' : c;
                             return "maze_" + name;
                         });

} // namespace
} // namespace ronny::pose::test
