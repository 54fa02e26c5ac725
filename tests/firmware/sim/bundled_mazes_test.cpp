// Every maze shipped in resources/mazes passes the track rules.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"

using namespace ronny::sim;

TEST(BundledMazes, AtLeastTwelveAndAllValid)
{
    int count = 0;
    for (const auto &entry : std::filesystem::directory_iterator(RONNY_MAZE_DIR)) {
        if (entry.path().extension() != ".txt")
            continue;
        ++count;
        const auto result = readMazeFile(entry.path().string());
        ASSERT_TRUE(result.maze) << entry.path() << ": " << describe(result.problems.front(), "");
        const auto problems = checkMaze(*result.maze);
        EXPECT_TRUE(problems.empty()) << describe(problems.front(), entry.path().filename().string());
    }
    EXPECT_GE(count, 12);
}
