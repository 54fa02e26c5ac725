// The 33x33 map model: squares, walls, goal, the robot, its path and heading.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "model/map_model.hpp"

using namespace ronny::model;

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
