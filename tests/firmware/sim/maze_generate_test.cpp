#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"
#include "sim/maze_generate.hpp"
#include "sim/maze_paths.hpp"

using namespace ronny::sim;

namespace {

// Links between neighbouring drivable squares, the start area left out.
int corridorLinks(const Maze &maze)
{
    int links = 0;
    for (Square s : maze.drivableSquares()) {
        if (maze.at(s) == Cell::Start)
            continue;
        for (GridDirection d : {GridDirection::East, GridDirection::South}) {
            const Square n = neighbour(s, d);
            links += maze.drivable(n) && maze.at(n) != Cell::Start ? 1 : 0;
        }
    }
    return links;
}

int squaresInMaze(const Maze &maze) { return static_cast<int>(maze.drivableSquares().size()) - 1; }

} // namespace

TEST(MazeGenerate, EverySeedGivesAValidMaze)
{
    for (uint64_t seed = 1; seed <= 200; ++seed)
        for (int loops : {0, 3}) {
            const Maze maze = generateMaze({seed, 15, loops, loops ? 1.0 : 0.5});
            const auto problems = checkMaze(maze);
            EXPECT_TRUE(problems.empty()) << "seed " << seed << ": " << describe(problems.front(), "gen")
                                          << "\n" << formatMaze(maze);
        }
}

TEST(MazeGenerate, TheSameSeedGivesTheSameMaze)
{
    EXPECT_EQ(formatMaze(generateMaze({42, 15, 2})), formatMaze(generateMaze({42, 15, 2})));
    EXPECT_NE(formatMaze(generateMaze({42, 15, 2})), formatMaze(generateMaze({43, 15, 2})));
}

TEST(MazeGenerate, WithoutLoopsTheCorridorsFormATree)
{
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        const Maze maze = generateMaze({seed, 11, 0, seed % 2 ? 1.0 : 0.5});
        EXPECT_EQ(corridorLinks(maze), squaresInMaze(maze) - 1) << "seed " << seed;
    }
}

TEST(MazeGenerate, LoopsAddCycles)
{
    const Maze maze = generateMaze({5, 15, 4});
    // Each opening adds one square and two links: one link more than a tree has.
    EXPECT_EQ(corridorLinks(maze), squaresInMaze(maze) - 1 + 4);
}

TEST(MazeGenerate, TheFillSetsHowMuchOfTheBoxIsDrivable)
{
    // 8 x 8 rooms; a tree over k rooms has 2k - 1 squares.
    EXPECT_EQ(squaresInMaze(generateMaze({9, 15, 0, 1.0})), 2 * 64 - 1);
    EXPECT_EQ(squaresInMaze(generateMaze({9, 15, 0, 0.5})), 2 * 32 - 1);
    EXPECT_EQ(squaresInMaze(generateMaze({9, 15, 0, 0.01})), 2 * 2 - 1);
    EXPECT_THROW(generateMaze({9, 15, 0, 0.0}), std::invalid_argument);
    EXPECT_THROW(generateMaze({9, 15, 0, 1.5}), std::invalid_argument);
}

TEST(MazeGenerate, HonoursTheSize)
{
    const Maze maze = generateMaze({3, 7, 0});
    EXPECT_EQ(maze.cols(), 7);
    EXPECT_EQ(maze.rows(), 8); // one more row for the start area
    EXPECT_TRUE(checkMaze(maze).empty());
}

TEST(MazeGenerate, RejectsBadSizes)
{
    EXPECT_THROW(generateMaze({1, 16, 0}), std::invalid_argument);
    EXPECT_THROW(generateMaze({1, 1, 0}), std::invalid_argument);
    EXPECT_THROW(generateMaze({1, 17, 0}), std::invalid_argument);
    EXPECT_THROW(generateMaze({1, 15, -1}), std::invalid_argument);
}
