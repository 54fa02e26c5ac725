// Every maze shipped in resources/mazes passes the track rules.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"
#include "tests/support/maze_files.hpp"

using namespace ronny::sim;

TEST(BundledMazes, AtLeastTwelveAndAllValid)
{
    const std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(RONNY_MAZE_DIR);
    for (const auto &file : files) {
        const auto result = readMazeFile(file.string());
        ASSERT_TRUE(result.maze) << file << ": " << describe(result.problems.front(), "");
        const auto problems = checkMaze(*result.maze);
        EXPECT_TRUE(problems.empty()) << describe(problems.front(), file.filename().string());
    }
    EXPECT_GE(files.size(), 12u);
}
