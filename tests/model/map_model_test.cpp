// The 33x33 map model: squares, walls, goal, seen walls, the robot's pose
// (pose::PoseEstimator, tested in tests/pose), its path and the window.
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

namespace {
// The path's points as map squares, run by run.
std::vector<std::vector<QPoint>> runsOf(const MapModel &map)
{
    std::vector<std::vector<QPoint>> runs;
    const auto &path = map.path();
    for (std::size_t run = 0; run < path.runCount(); ++run) {
        runs.emplace_back();
        for (std::size_t i = path.runBegin(run); i < path.runEnd(run); ++i) {
            const auto &point = path.points()[i];
            runs.back().push_back(QPoint(static_cast<int>(std::lround(point.xMm / 400)),
                                         static_cast<int>(std::lround(point.yMm / 400))));
        }
    }
    return runs;
}
} // namespace

TEST(MapModel, TheRobotIsWhereThePoseEstimateIs)
{
    MapModel map;
    EXPECT_FALSE(map.robot().has_value());
    map.moveRobot(QPoint(16, 16)); // entering the maze, facing north
    EXPECT_EQ(map.robot(), QPoint(16, 16));
    map.addOdometry(0, 90);
    map.addOdometry(300, 0); // west, into the next square
    EXPECT_EQ(map.robot(), QPoint(16, 15));
    EXPECT_EQ(map.pose()->square(), (ronny::pose::MapSquare{16, 15}));
}

TEST(MapModel, ThePathFollowsThePose)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(15, 16));
    map.moveRobot(QPoint(16, 16));
    const std::vector<std::vector<QPoint>> expected{{QPoint(16, 16), QPoint(15, 16), QPoint(16, 16)}};
    EXPECT_EQ(runsOf(map), expected);
}

TEST(MapModel, RobotPositionsSlideTheWindow)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(4, 16));
    EXPECT_TRUE(map.window().contains(QPoint(4, 16)));
    EXPECT_EQ(map.window().origin(), QPoint(4, 8));
}

TEST(MapModel, TheWindowKeepsTheRobotInViewWhateverElseArrives)
{
    // The maze reaches north to row 2; the robot comes back to the start
    // area at row 17 at the end of the mission: both fit in 17 rows, and the
    // window shows both (the marker went missing below the window's edge).
    MapModel map;
    map.markWall(QPoint(1, 16));
    map.markDrivable(QPoint(2, 16));
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(17, 16));
    EXPECT_TRUE(map.window().contains(QPoint(17, 16)));
    EXPECT_TRUE(map.window().contains(QPoint(1, 16)));
    // Data farther than any maze: the robot stays in view.
    map.markWall(QPoint(0, 0));
    map.markWall(QPoint(32, 32));
    EXPECT_TRUE(map.window().contains(*map.robot()));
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
    EXPECT_EQ(runsOf(map), (std::vector<std::vector<QPoint>>{{QPoint(15, 16)}}));
    EXPECT_EQ(map.window().origin(), QPoint(8, 8));
}

TEST(MapModel, ANewSessionForgetsThePoseAndNeverJoinsThePaths)
{
    MapModel map;
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(15, 16));
    map.markDrivable(QPoint(15, 16));
    // "Keep on new link": the squares and the old path stay.
    map.startSession(true);
    EXPECT_FALSE(map.pose().has_value());
    EXPECT_EQ(map.cell(QPoint(15, 16)), CellState::Drivable);
    // The new robot starts in the start area; its path is a run of its own.
    map.addOdometry(200, 0);
    map.addOdometry(200, 0);
    const auto runs = runsOf(map);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0], (std::vector<QPoint>{QPoint(16, 16), QPoint(15, 16)}));
    EXPECT_EQ(runs[1].front(), QPoint(17, 16));
    // Without keeping the map nothing of the old session is left.
    map.startSession(false);
    EXPECT_EQ(map.path().runCount(), 0u);
    EXPECT_EQ(map.cell(QPoint(15, 16)), CellState::Unexplored);
    map.clear();
    EXPECT_FALSE(map.pose().has_value());
}

TEST(MapModel, IrReadingsMapWallsThatResetMapForgets)
{
    MapModel map;
    map.moveRobot(QPoint(10, 16)); // no heading yet
    map.seeWithIr({140, 140, 140, 140, 230});
    EXPECT_EQ(map.seenWallCount(), 0);
    map.moveRobot(QPoint(9, 16)); // north
    QSignalSpy changed(&map, &MapModel::changed);
    for (int i = 0; i < 3; ++i)
        map.seeWithIr({140, 140, 140, 140, 230});
    EXPECT_TRUE(map.seenWall(QPoint(9, 15)));
    EXPECT_TRUE(map.seenWall(QPoint(9, 17)));
    EXPECT_TRUE(map.seenWall(QPoint(8, 16)));
    EXPECT_EQ(map.seenWallCount(), 3);
    EXPECT_GE(changed.count(), 1);
    // A wall the robot reports is the robot's, not the station's.
    map.markWall(QPoint(9, 15));
    EXPECT_FALSE(map.seenWall(QPoint(9, 15)));
    map.reset();
    EXPECT_EQ(map.seenWallCount(), 0);
    EXPECT_FALSE(map.seenWall(QPoint(8, 16)));
}
