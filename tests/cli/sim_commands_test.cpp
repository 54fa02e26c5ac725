// `ronny maze check|generate` and `ronny mission --json`, run as a user would.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"

namespace {

struct Result {
    int status = -1;
    std::string out;
};

// Runs `ronny ARGS` through the shell, capturing stdout (stderr dropped,
// or with `withErrors` captured with it).
Result runRonny(const std::string &args, bool withErrors = false)
{
    Result result;
    const std::string command = std::string("'") + RONNY_CLI_PATH + "' " + args + (withErrors ? " 2>&1" : " 2>/dev/null");
    FILE *pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return result;
    char buffer[4096];
    size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        result.out.append(buffer, got);
    const int status = ::pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string tempFile(const std::string &name, const std::string &contents)
{
    const auto path = std::filesystem::temp_directory_path() / ("ronny-sim-test-" + name);
    std::ofstream(path) << contents;
    return path.string();
}

} // namespace

TEST(CliMaze, CheckAcceptsABundledMaze)
{
    const Result result = runRonny(std::string("maze check '") + RONNY_MAZES_DIR + "/07-loop-replan.txt'");
    EXPECT_EQ(result.status, 0);
    EXPECT_NE(result.out.find("valid maze"), std::string::npos);
}

TEST(CliMaze, CheckListsEveryProblemWithLineAndColumn)
{
    const std::string path = tempFile("bad.txt", "; comment\n#G..#\n#..##\n#.#.#\n#S###\n");
    const Result result = runRonny("maze check '" + path + "'");
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.out.find(path + ":2:2: 2 x 2 block"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find(path + ":4:4: drivable square not reachable"), std::string::npos) << result.out;
    std::filesystem::remove(path);
}

TEST(CliMaze, CheckReportsAMissingFile)
{
    EXPECT_EQ(runRonny("maze check /nonexistent/ronny/maze.txt").status, 1);
}

TEST(CliMaze, GenerateWritesAValidMazeAndRepeatsItsSeed)
{
    const Result first = runRonny("maze generate --seed 12 --size 11 --loops 2");
    ASSERT_EQ(first.status, 0);
    const auto parsed = ronny::sim::parseMaze(first.out);
    ASSERT_TRUE(parsed.maze);
    EXPECT_TRUE(ronny::sim::checkMaze(*parsed.maze).empty());
    EXPECT_EQ(parsed.maze->cols(), 11);
    EXPECT_EQ(runRonny("maze generate --seed 12 --size 11 --loops 2").out, first.out);
}

TEST(CliMaze, UsageErrorsExitWithTwo)
{
    EXPECT_EQ(runRonny("maze").status, 2);
    EXPECT_EQ(runRonny("maze generate").status, 2);
    EXPECT_EQ(runRonny("maze generate --seed x").status, 2);
    EXPECT_EQ(runRonny("maze generate --seed 1 --size 16").status, 2);
    EXPECT_EQ(runRonny("maze frobnicate").status, 2);
}

TEST(CliMission, JsonHasExactlyTheListedKeysAndTheExitStatusFollowsThem)
{
    const std::string record = (std::filesystem::temp_directory_path() / "ronny-sim-test-record.bin").string();
    const Result result =
        runRonny(std::string("mission --maze '") + RONNY_MAZES_DIR + "/01-straight.txt' --seed 3 --json --record '" + record + "'");
    const auto json = nlohmann::json::parse(result.out); // exactly one object, nothing else
    ASSERT_TRUE(json.is_object());
    const std::vector<std::string> keys = {"completed",        "mapping_time_s",       "rescue_time_s",
                                           "total_time_s",     "shortest_path_correct", "rescue_path_squares",
                                           "optimal_path_squares", "collisions",        "squares_explored",
                                           "squares_drivable", "package_in_goal",  "package_picked_up"};
    EXPECT_EQ(json.size(), keys.size());
    for (const std::string &key : keys)
        EXPECT_TRUE(json.contains(key)) << key;
    EXPECT_EQ(json["optimal_path_squares"], 6);
    EXPECT_EQ(json["squares_drivable"], 6);
    // The rules' total: mapping + 3 x rescue, less 30 s for the package the claw picked up.
    if (json["completed"].get<bool>() && json["shortest_path_correct"].get<bool>() && json["package_in_goal"].get<bool>()) {
        EXPECT_NEAR(json["total_time_s"].get<double>(),
                    json["mapping_time_s"].get<double>() + 3 * json["rescue_time_s"].get<double>() -
                        (json["package_picked_up"].get<bool>() ? 30.0 : 0.0),
                    0.002);
    }
    const bool success = json["completed"].get<bool>() && json["shortest_path_correct"].get<bool>() &&
                         json["collisions"].get<int>() == 0 && json["package_in_goal"].get<bool>();
    EXPECT_EQ(result.status, success ? 0 : 1);
    // The recording is a session file that `ronny decode` reads back without errors.
    const Result decoded = runRonny("decode '" + record + "'");
    EXPECT_EQ(decoded.status, 0);
    EXPECT_NE(decoded.out.find("\"mapped_goal\""), std::string::npos);
    EXPECT_EQ(decoded.out.find("\"error\""), std::string::npos);
    std::filesystem::remove(record);
}

TEST(CliMission, RefusesAnInvalidMaze)
{
    const std::string path = tempFile("nogoal.txt", "#.#\n#S#\n");
    EXPECT_EQ(runRonny("mission --maze '" + path + "'").status, 2);
    std::filesystem::remove(path);
    EXPECT_EQ(runRonny("mission").status, 2);
}

TEST(CliMission, TakesABundledRobotProfileByName)
{
    const std::string maze = std::string(" --maze '") + RONNY_MAZES_DIR + "/01-straight.txt' --json";
    const Result nominal = runRonny("mission --robot nominal" + maze);
    EXPECT_EQ(nominal.status, 0);
    EXPECT_EQ(nominal.out, runRonny("mission" + maze).out);
    // The 2015-measured robot turns 14 % short (docs/robot-profiles.md): the
    // mission fails, and says so in its exit status.
    const Result measured = runRonny("mission --robot 2015-measured" + maze);
    EXPECT_EQ(measured.status, 1);
    EXPECT_FALSE(nlohmann::json::parse(measured.out).at("completed").get<bool>());
}

TEST(CliMission, RefusesABadRobotProfileSayingWhereAndWhy)
{
    const std::string maze = std::string(" --maze '") + RONNY_MAZES_DIR + "/01-straight.txt'";
    const std::string profile = tempFile("robot.txt", "name bad\nmotor_lag_ms fast\n");
    const Result bad = runRonny("mission --robot '" + profile + "'" + maze, true);
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.out.find(profile + ":2: motor_lag_ms must be a number, not \"fast\""), std::string::npos) << bad.out;
    std::filesystem::remove(profile);
    const Result unknown = runRonny("mission --robot no-such-robot" + maze, true);
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.out.find("the bundled profiles: 2015-measured, nominal"), std::string::npos) << unknown.out;
    EXPECT_EQ(runRonny("mission --robot" + maze).status, 2);
}
