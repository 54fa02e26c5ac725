// The whole autonomous mission on every bundled maze, on generated mazes for
// seeds 1 to 50 and on full 15 x 15 ones for seeds 1 to 10: each must succeed
// (completed within the time limit, shortest rescue path, no collision,
// package in the goal). Prints the mean total time (the competition score;
// lower is better).
//
// Under the sanitizers a mission runs about ten times slower, so the
// sanitizer build runs the first seeds of each set and skips the rest,
// saying so; the release build's tests (release-check in the test command) run
// every seed.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/maze_file.hpp"
#include "sim/maze_generate.hpp"
#include "sim/mission_run.hpp"
#include "tests/support/maze_files.hpp"
#include "tests/support/sanitized_build.hpp"

using namespace ronny::sim;
using ronny::test::kSanitizedBuild;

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
    const std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(RONNY_MAZE_DIR);
    ASSERT_GE(files.size(), 12u);
    Tally tally;
    for (const auto &file : files) {
        const auto read = readMazeFile(file.string());
        ASSERT_TRUE(read.maze) << file;
        tally.add(file.filename().string(), runMission(*read.maze, {}));
    }
    tally.print("bundled mazes");
}

namespace {

// Missions on 15 x 15 mazes generated like `shape` for seeds first..last (the
// simulation's seed the same).
void runGeneratedMazes(const char *what, uint64_t first, uint64_t last, MazeGenerateOptions shape)
{
    Tally tally;
    for (uint64_t seed = first; seed <= last; ++seed) {
        SimulationOptions options;
        options.seed = seed;
        shape.seed = seed;
        tally.add(std::string(what) + " seed " + std::to_string(seed), runMission(generateMaze(shape), options));
    }
    tally.print(what);
}

// The hardest generated case: corridors through the whole box.
const MazeGenerateOptions kFullBox = {1, 15, 0, 1.0};

constexpr const char *kReleaseOnly = "sanitizer build: these seeds run in the release build's tests (release-check)";

} // namespace

TEST(Mission, GeneratedMazesForSeeds1To10Succeed) { runGeneratedMazes("generated maze", 1, 10, {}); }

TEST(Mission, GeneratedMazesForSeeds11To50Succeed)
{
    if (kSanitizedBuild)
        GTEST_SKIP() << kReleaseOnly;
    runGeneratedMazes("generated maze", 11, 50, {});
}

TEST(Mission, FullFifteenByFifteenMazesForSeeds1To3Succeed)
{
    runGeneratedMazes("full maze", 1, 3, kFullBox);
}

TEST(Mission, FullFifteenByFifteenMazesForSeeds4To10Succeed)
{
    if (kSanitizedBuild)
        GTEST_SKIP() << kReleaseOnly;
    runGeneratedMazes("full maze", 4, 10, kFullBox);
}
