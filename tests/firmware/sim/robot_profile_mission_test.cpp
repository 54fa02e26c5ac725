// Missions with the bundled robot profiles and the firmware's default
// calibration: the nominal profile is the world the other mission tests
// run in, byte for byte; on the 2015-measured robot (0.857 degree per
// rotation unit, 30 ms motors) the turns come out 14 % short and most
// missions end in a collision (docs/robot-profiles.md has the figures).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/maze_file.hpp"
#include "sim/mission_run.hpp"
#include "sim/robot_profile_file.hpp"
#include "tests/support/maze_files.hpp"

using namespace ronny::sim;

namespace {

RobotProfile bundledRobot(const std::string &name)
{
    const auto read = readRobotProfileFile(std::string(RONNY_ROBOT_DIR) + "/" + name + ".txt");
    if (!read.profile)
        ADD_FAILURE() << describe(read.problems.front(), name);
    return read.profile.value_or(RobotProfile{});
}

Maze bundledMaze(const std::filesystem::path &file)
{
    const auto read = readMazeFile(file.string());
    if (!read.maze)
        ADD_FAILURE() << file;
    return read.maze.value_or(Maze(1, 1));
}

MissionRun missionWith(const Maze &maze, const RobotProfile &robot)
{
    SimulationOptions options;
    options.world.robot = robot;
    return runMission(maze, options);
}

} // namespace

TEST(RobotProfileMission, TheNominalProfileFileIsTheDefaultWorldByteForByte)
{
    const Maze maze = bundledMaze(std::filesystem::path(RONNY_MAZE_DIR) / "02-turns.txt");
    const MissionRun byDefault = runMission(maze, {});
    const MissionRun nominal = missionWith(maze, bundledRobot("nominal"));
    EXPECT_TRUE(nominal.report.success()) << missionReportJson(nominal.report);
    EXPECT_EQ(nominal.pcStream, byDefault.pcStream);
    EXPECT_EQ(missionReportJson(nominal.report), missionReportJson(byDefault.report));
}

// Measured (seed 1, every bundled maze): 1 of 13 succeeds; 10 abort after a
// collision, 2 end without the goal. (Most abort within 20 s of simulated
// time: the whole set takes under a second in a release build.)
TEST(RobotProfileMission, The2015MeasuredRobotCollidesOnMostBundledMazes)
{
    const RobotProfile measured = bundledRobot("2015-measured");
    const std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(RONNY_MAZE_DIR);
    ASSERT_GE(files.size(), 12u);
    int successes = 0, collided = 0;
    for (const auto &file : files) {
        const MissionRun run = missionWith(bundledMaze(file), measured);
        successes += run.report.success() ? 1 : 0;
        collided += run.report.collisions > 0 ? 1 : 0;
        std::printf("%-28s %s collisions %d, explored %d of %d, final state %s\n", file.filename().string().c_str(),
                    run.report.success() ? "ok    " : "FAILED", run.report.collisions, run.report.squaresExplored,
                    run.report.squaresDrivable, run.finalState.c_str());
    }
    const int mazes = static_cast<int>(files.size());
    std::printf("2015-measured: %d of %d missions succeeded, %d collided\n", successes, mazes, collided);
    EXPECT_LE(successes * 4, mazes) << "the short turns should fail most missions";
    EXPECT_GE(collided * 2, mazes) << "most failures should be collisions after a short turn";
}
