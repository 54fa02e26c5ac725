// The real images on emulated chips: `ronny report` of a recording made with
// `ronny mission --emulated --record` agrees with that mission's own score
// (the same judge as `ronny mission`; report_agreement.hpp). The sanitizer
// build checks one bundled maze (mission_test.cpp); the release build's
// tests every bundled maze and generated mazes (seeds 1-2).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/maze_files.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/firmware/emu/report_agreement.hpp"
#include "tests/support/sanitized_build.hpp"

namespace ronny::emu::test {
namespace {

constexpr bool kOnlyTheFirstMaze = ronny::test::kSanitizedBuild;

void missionAndReport(const std::string &maze, const std::string &seed, const std::string &name)
{
    const std::string record = std::string(RONNY_EMU_WORK_DIR) + "/report-" + name + ".ronnyrec";
    const auto mission = ronny::test::runProcess(
        {RONNY_CLI_PROGRAM, "mission", "--emulated", "--json", "--maze", maze, "--seed", seed, "--record", record});
    ASSERT_EQ(mission.exitStatus, 0) << name << ": " << mission.out << mission.err;
    expectReportAgrees(record, lastJsonLine(mission.out), name);
}

TEST(ReportAgreement, EveryBundledMazeAndGeneratedMazesOnTheEmulatedChips)
{
    if (kOnlyTheFirstMaze)
        GTEST_SKIP() << "sanitizer build: these missions run in the release build's tests";
    const std::vector<std::filesystem::path> mazes = ronny::test::mazeFilesIn(RONNY_EMU_MAZE_DIR);
    ASSERT_GE(mazes.size(), 12u);
    for (const auto &maze : mazes)
        missionAndReport(maze.string(), "1", maze.stem().string());
    for (int seed = 1; seed <= 2; ++seed) {
        const std::string file = std::string(RONNY_EMU_WORK_DIR) + "/report-maze-" + std::to_string(seed) + ".txt";
        const auto generated =
            ronny::test::runProcess({RONNY_CLI_PROGRAM, "maze", "generate", "--seed", std::to_string(seed)});
        ASSERT_EQ(generated.exitStatus, 0) << generated.err;
        FILE *out = std::fopen(file.c_str(), "w");
        ASSERT_NE(out, nullptr);
        std::fputs(generated.out.c_str(), out);
        std::fclose(out);
        missionAndReport(file, std::to_string(seed), "generated-" + std::to_string(seed));
    }
}

} // namespace
} // namespace ronny::emu::test
