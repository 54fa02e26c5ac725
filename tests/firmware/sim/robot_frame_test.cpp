#include <gtest/gtest.h>

#include "sim/robot_frame.hpp"
#include "tests/firmware/sim/sim_test_mazes.hpp"

using namespace ronny::sim;
using ronny::sim::test::mazeFromText;

namespace {

// The entrance is (16,16), the start area behind it (17,16), the square
// ahead (15,16) and the square to the robot's right at the start (16,17).
void expectStandardFrame(const Maze &maze, Square ahead, Square right)
{
    const RobotFrame frame(maze);
    EXPECT_EQ(frame.toMap(*maze.entrance()), (MapCoordinate{16, 16}));
    EXPECT_EQ(frame.toMap(*maze.start()), (MapCoordinate{17, 16}));
    EXPECT_EQ(frame.toMap(ahead), (MapCoordinate{15, 16}));
    EXPECT_EQ(frame.toMap(right), (MapCoordinate{16, 17}));
    for (Square square : maze.drivableSquares())
        EXPECT_EQ(frame.toSquare(frame.toMap(square)), square);
}

} // namespace

TEST(RobotFrame, StartOnTheBottomEdgeKeepsTheFileAsDrawn)
{
    const Maze maze = mazeFromText("#####\n#G..#\n##..#\n###S#\n");
    // Not a valid maze (2x2), but the frame only needs S and its entrance.
    EXPECT_EQ(RobotFrame(maze).north(), GridDirection::North);
    expectStandardFrame(maze, {1, 3}, {2, 4});
}

TEST(RobotFrame, StartOnTheEastEdgeTurnsWestIntoNorth)
{
    const Maze maze = mazeFromText("#####\n#G..S\n#####\n");
    EXPECT_EQ(RobotFrame(maze).north(), GridDirection::West);
    expectStandardFrame(maze, {1, 2}, {0, 3});
}

TEST(RobotFrame, StartOnTheTopEdgeTurnsSouthIntoNorth)
{
    const Maze maze = mazeFromText("#S#\n#.#\n#G#\n");
    EXPECT_EQ(RobotFrame(maze).north(), GridDirection::South);
    expectStandardFrame(maze, {2, 1}, {1, 0});
}

TEST(RobotFrame, StartOnTheWestEdgeTurnsEastIntoNorth)
{
    const Maze maze = mazeFromText("####\nS.G#\n####\n");
    EXPECT_EQ(RobotFrame(maze).north(), GridDirection::East);
    expectStandardFrame(maze, {1, 2}, {2, 1});
}

TEST(RobotFrame, RefusesAMazeWithoutEntrance)
{
    EXPECT_THROW(RobotFrame(mazeFromText("#G#\n")), std::invalid_argument);
}
