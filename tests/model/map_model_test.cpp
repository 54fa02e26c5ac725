// The 33x33 map model: squares, walls, goal, the robot, its path and heading.
#include <QSignalSpy>
#include <cmath>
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

TEST(MapModel, OdometryDeadReckonsThePoseFromTheStartArea)
{
    MapModel map;
    EXPECT_FALSE(map.pose().has_value());
    QSignalSpy changed(&map, &MapModel::changed);
    // 400 mm is a square; the robot starts south of the start square, facing north.
    map.addOdometry(200, 0);
    map.addOdometry(200, 0);
    ASSERT_TRUE(map.pose().has_value());
    EXPECT_NEAR(map.pose()->cell.x(), 16.0, 1e-9);
    EXPECT_NEAR(map.pose()->cell.y(), 16.0, 1e-9);
    EXPECT_EQ(changed.count(), 2);
    // Counter-clockwise is positive: a quarter turn left faces west.
    for (int i = 0; i < 9; ++i) {
        map.addOdometry(0, 10);
    }
    EXPECT_NEAR(map.pose()->headingDeg, 90.0, 1e-9);
    map.addOdometry(-120, 0); // reversing: east
    map.addOdometry(-120, 0);
    EXPECT_NEAR(map.pose()->cell.y(), 16.6, 1e-9);
    EXPECT_NEAR(map.pose()->cell.x(), 16.0, 1e-9);
    map.addOdometry(0, -100); // right past north: wraps into [0, 360)
    EXPECT_NEAR(map.pose()->headingDeg, 350.0, 1e-9);
    EXPECT_EQ(map.pose()->square(), QPoint(16, 17));
    // The robot is never drawn as moved on the map's own data.
    EXPECT_FALSE(map.robot().has_value());
    EXPECT_TRUE(map.path().isEmpty());
}

TEST(MapModel, TurningWhileDrivingMovesAlongTheMeanHeading)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.addOdometry(400, 90); // an arc: on average north-west
    EXPECT_NEAR(map.pose()->cell.x(), 16.0 - std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(map.pose()->cell.y(), 16.0 - std::sqrt(0.5), 1e-9);
}

TEST(MapModel, APositionSnapsTheEstimateAndKeepsTheOdometryHeading)
{
    MapModel map;
    map.addOdometry(300, 30);
    map.moveRobot(QPoint(14, 16));
    EXPECT_EQ(map.pose()->cell, QPointF(14, 16));
    EXPECT_NEAR(map.pose()->headingDeg, 30.0, 1e-9);
    map.addOdometry(0, -30);
    map.addOdometry(100, 0);
    EXPECT_NEAR(map.pose()->cell.x(), 13.75, 1e-9);
    map.clear();
    EXPECT_FALSE(map.pose().has_value());
}

TEST(MapModel, WithoutRotationTheHeadingIsTheLastMoves)
{
    MapModel map; // the 2015 dialect: odometry carries distance only
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(16, 17)); // east
    EXPECT_NEAR(map.pose()->headingDeg, 270.0, 1e-9);
    map.addOdometry(200, std::nullopt);
    EXPECT_NEAR(map.pose()->cell.y(), 17.5, 1e-9);
    map.moveRobot(QPoint(17, 17)); // south
    EXPECT_NEAR(map.pose()->headingDeg, 180.0, 1e-9);
}
