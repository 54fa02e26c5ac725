// The whole autonomous mission on every bundled maze, on generated mazes for
// seeds 1 to 50 and on full 15 x 15 ones for seeds 1 to 10: each must succeed
// (completed within the time limit, shortest rescue path, no collision,
// package in the goal). Prints the mean total time (the competition score;
// lower is better).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "maze_file.hpp"
#include "maze_generate.hpp"
#include "mission_run.hpp"

using namespace ronny::sim;

namespace {

struct Tally {
    int runs = 0;
    int successes = 0;
    double totalTime = 0.0;
    void add(const std::string &name, const MissionRun &run)
    {
        ++runs;
        successes += run.report.success() ? 1 : 0;
        totalTime += run.report.totalTimeS;
        std::printf("%-28s %s total %6.1f s  final state %s\n", name.c_str(),
                    run.report.success() ? "ok    " : "FAILED", run.report.totalTimeS, run.finalState.c_str());
        EXPECT_TRUE(run.report.success()) << name << ": " << missionReportJson(run.report) << " final state "
                                          << run.finalState;
        EXPECT_EQ(run.decoderErrors, 0u) << name;
    }
    void print(const char *what) const
    {
        std::printf("%s: %d of %d missions succeeded, mean total time %.1f s\n", what, successes, runs,
                    runs ? totalTime / runs : 0.0);
    }
};

} // namespace

TEST(Mission, EveryBundledMazeSucceeds)
{
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(RONNY_MAZE_DIR))
        if (entry.path().extension() == ".txt")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 12u);
    Tally tally;
    for (const auto &file : files) {
        const auto read = readMazeFile(file.string());
        ASSERT_TRUE(read.maze) << file;
        tally.add(file.filename().string(), runMission(*read.maze, {}));
    }
    tally.print("bundled mazes");
}

TEST(Mission, GeneratedMazesForSeeds1To50Succeed)
{
    Tally tally;
    for (uint64_t seed = 1; seed <= 50; ++seed) {
        SimulationOptions options;
        options.seed = seed;
        tally.add("generated seed " + std::to_string(seed), runMission(generateMaze({seed, 15, 0}), options));
    }
    tally.print("generated mazes");
}

TEST(Mission, FullFifteenByFifteenMazesForSeeds1To10Succeed)
{
    // The hardest generated case: corridors through the whole box.
    Tally tally;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
        SimulationOptions options;
        options.seed = seed;
        tally.add("full maze seed " + std::to_string(seed), runMission(generateMaze({seed, 15, 0, 1.0}), options));
    }
    tally.print("full generated mazes");
}
