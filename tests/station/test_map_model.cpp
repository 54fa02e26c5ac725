// The 33x33 map model and the sliding rules of its 17x17 window.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "model/map_model.hpp"

using namespace ronny::model;

TEST(MapWindow, StartsCentredOnTheStartSquare)
{
    MapWindow window;
    EXPECT_EQ(window.origin(), QPoint(8, 8));
    EXPECT_TRUE(window.contains(QPoint(16, 16)));
    EXPECT_TRUE(window.contains(QPoint(8, 24)));
    EXPECT_FALSE(window.contains(QPoint(7, 16)));
    EXPECT_FALSE(window.contains(QPoint(16, 25)));
}

TEST(MapWindow, DataInsideTheWindowDoesNotMoveIt)
{
    MapWindow window;
    EXPECT_FALSE(window.include(QPoint(8, 8)));
    EXPECT_FALSE(window.include(QPoint(24, 24)));
    EXPECT_EQ(window.origin(), QPoint(8, 8));
}

TEST(MapWindow, SlidesByTheLeastDistanceToShowNewData)
{
    MapWindow window;
    EXPECT_TRUE(window.include(QPoint(5, 16))); // three rows north of the window
    EXPECT_EQ(window.origin(), QPoint(5, 8));
    EXPECT_TRUE(window.include(QPoint(16, 27))); // three columns east
    EXPECT_EQ(window.origin(), QPoint(5, 11));
    EXPECT_TRUE(window.contains(QPoint(5, 16)));
    EXPECT_TRUE(window.contains(QPoint(16, 27)));
}

TEST(MapWindow, KeepsAllDataVisibleWhileItFits)
{
    MapWindow window;
    // A maze 17 squares tall whose data arrives from both ends.
    window.include(QPoint(2, 16));
    window.include(QPoint(18, 16));
    EXPECT_EQ(window.origin().x(), 2);
    for (int row = 2; row <= 18; ++row) {
        EXPECT_TRUE(window.contains(QPoint(row, 16))) << row;
    }
}

TEST(MapWindow, DataAtTheMapsEdgesClampsTheWindowInsideTheMap)
{
    MapWindow window;
    window.include(QPoint(0, 0));
    EXPECT_EQ(window.origin(), QPoint(0, 0));
    EXPECT_TRUE(window.contains(QPoint(0, 0)));

    MapWindow other;
    other.include(QPoint(32, 32));
    EXPECT_EQ(other.origin(), QPoint(16, 16));
    EXPECT_TRUE(other.contains(QPoint(32, 32)));

    MapWindow corner;
    corner.include(QPoint(0, 32));
    EXPECT_EQ(corner.origin(), QPoint(0, 16));
}

TEST(MapWindow, DataWiderThanTheWindowKeepsTheNewestVisible)
{
    MapWindow window;
    window.include(QPoint(0, 16));
    window.include(QPoint(30, 16)); // 31 rows apart: cannot all be shown
    EXPECT_TRUE(window.contains(QPoint(30, 16)));
    EXPECT_EQ(window.origin().x(), 14);
    window.include(QPoint(1, 16));
    EXPECT_TRUE(window.contains(QPoint(1, 16)));
}

TEST(MapWindow, ResetForgetsDataAndRecentres)
{
    MapWindow window;
    window.include(QPoint(0, 0));
    window.reset();
    EXPECT_EQ(window.origin(), QPoint(8, 8));
    EXPECT_TRUE(window.dataBounds().isNull());
}

TEST(MapModel, StoresSquaresWallsAndGoal)
{
    MapModel map;
    EXPECT_EQ(map.cell(QPoint(16, 16)), CellState::Unexplored);
    EXPECT_TRUE(map.markDrivable(QPoint(16, 16)));
    EXPECT_TRUE(map.markWall(QPoint(16, 15)));
    EXPECT_TRUE(map.markGoal(QPoint(12, 16)));
    EXPECT_EQ(map.cell(QPoint(16, 16)), CellState::Drivable);
    EXPECT_EQ(map.cell(QPoint(16, 15)), CellState::Wall);
    EXPECT_EQ(map.cell(QPoint(12, 16)), CellState::Drivable);
    EXPECT_EQ(map.goal(), QPoint(12, 16));
    EXPECT_EQ(map.count(CellState::Drivable), 2);
    EXPECT_EQ(map.count(CellState::Wall), 1);
    EXPECT_EQ(map.count(CellState::Unexplored), 33 * 33 - 3);
}

TEST(MapModel, RefusesCoordinatesOutsideTheMap)
{
    MapModel map;
    QSignalSpy changed(&map, &MapModel::changed);
    EXPECT_FALSE(map.markDrivable(QPoint(33, 0)));
    EXPECT_FALSE(map.markWall(QPoint(0, -1)));
    EXPECT_FALSE(map.markGoal(QPoint(40, 40)));
    EXPECT_FALSE(map.moveRobot(QPoint(-1, 5)));
    EXPECT_EQ(changed.count(), 0);
    EXPECT_EQ(map.count(CellState::Unexplored), 33 * 33);
    EXPECT_FALSE(map.robot().has_value());
    EXPECT_EQ(map.window().origin(), QPoint(8, 8));
}

TEST(MapModel, AcceptsDataOnTheOuterRing)
{
    MapModel map;
    for (int i = 0; i < 33; ++i) {
        EXPECT_TRUE(map.markWall(QPoint(0, i)));
        EXPECT_TRUE(map.markWall(QPoint(32, i)));
    }
    EXPECT_EQ(map.cell(QPoint(0, 32)), CellState::Wall);
    EXPECT_EQ(map.cell(QPoint(32, 0)), CellState::Wall);
    EXPECT_TRUE(map.window().contains(QPoint(32, 32)));
}

TEST(MapModel, HeadingFollowsTheLastMove)
{
    MapModel map;
    EXPECT_EQ(map.heading(), Heading::North);
    map.moveRobot(QPoint(16, 16));
    EXPECT_EQ(map.heading(), Heading::North);
    map.moveRobot(QPoint(16, 17));
    EXPECT_EQ(map.heading(), Heading::East);
    map.moveRobot(QPoint(17, 17));
    EXPECT_EQ(map.heading(), Heading::South);
    map.moveRobot(QPoint(17, 17)); // no move: heading kept
    EXPECT_EQ(map.heading(), Heading::South);
    map.moveRobot(QPoint(17, 16));
    EXPECT_EQ(map.heading(), Heading::West);
    map.moveRobot(QPoint(16, 16));
    EXPECT_EQ(map.heading(), Heading::North);
}

TEST(MapModel, PathKeepsEachDistinctPositionOnce)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(15, 16));
    map.moveRobot(QPoint(16, 16));
    const QVector<QPoint> expected{QPoint(16, 16), QPoint(15, 16), QPoint(16, 16)};
    EXPECT_EQ(map.path(), expected);
}

TEST(MapModel, RobotPositionsSlideTheWindow)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(4, 16));
    EXPECT_TRUE(map.window().contains(QPoint(4, 16)));
    EXPECT_EQ(map.window().origin(), QPoint(4, 8));
}

TEST(MapModel, ResetClearsTheMapButKeepsTheRobot)
{
    MapModel map;
    map.markWall(QPoint(3, 3));
    map.markGoal(QPoint(4, 4));
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(15, 16));
    QSignalSpy changed(&map, &MapModel::changed);
    map.reset();
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(map.count(CellState::Unexplored), 33 * 33);
    EXPECT_FALSE(map.goal().has_value());
    EXPECT_EQ(map.robot(), QPoint(15, 16));
    EXPECT_EQ(map.path(), QVector<QPoint>{QPoint(15, 16)});
    EXPECT_EQ(map.window().origin(), QPoint(8, 8));
}
