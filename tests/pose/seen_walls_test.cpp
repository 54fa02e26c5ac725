// What the IR sensors say about the squares around the robot
// (ir_sightings.hpp, seen_walls.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pose/ir_sightings.hpp"
#include "pose/seen_walls.hpp"
#include "sim/robot_frame.hpp"
#include "sim/robot_geometry.hpp"
#include "tests/support/in_process_robot.hpp"

namespace ronny::pose {
namespace {

const std::array<IrRange, RONNY_IR_COUNT> kRanges = {{{71, 304}, {71, 304}, {71, 304}, {71, 304}, {148, 891}}};

Pose at(double x, double y, double heading)
{
    Pose pose;
    pose.xMm = x;
    pose.yMm = y;
    pose.headingDeg = heading;
    return pose;
}

bool contains(const std::vector<MapSquare> &squares, MapSquare square)
{
    return std::find(squares.begin(), squares.end(), square) != squares.end();
}

TEST(IrSightings, ACentredRobotSeesTheWallsBesideAndAheadOfIt)
{
    // Centred in square (10, 16) facing north, as the control unit's
    // geometry assumes: 140 mm on each side, 230 mm ahead.
    const IrSightings seen = sightIrWalls(at(4000, 6400, 0), {140, 140, 140, 140, 230}, kRanges);
    EXPECT_TRUE(contains(seen.walls, {10, 15})); // west: the left sensors
    EXPECT_TRUE(contains(seen.walls, {10, 17})); // east
    EXPECT_TRUE(contains(seen.walls, {9, 16}));  // north: the front sensor
    EXPECT_EQ(seen.walls.size(), 5u);
    EXPECT_TRUE(contains(seen.open, {10, 16}));
    // Facing east, the left side is north.
    const IrSightings east = sightIrWalls(at(4000, 6400, 270), {140, 140, RONNY_IR_ABOVE_RANGE, RONNY_IR_ABOVE_RANGE, 630},
                                          kRanges);
    EXPECT_TRUE(contains(east.walls, {9, 16}));
    EXPECT_TRUE(contains(east.walls, {10, 18})); // two squares ahead
    EXPECT_FALSE(contains(east.walls, {11, 16}));
    EXPECT_TRUE(contains(east.open, {10, 17}));
}

TEST(IrSightings, DoubtfulReadingsNameNoWall)
{
    // Turned 45 degrees: every ray meets a boundary at a slant.
    EXPECT_TRUE(sightIrWalls(at(4000, 6400, 45), {140, 140, 140, 140, 230}, kRanges).walls.empty());
    // Range codes, readings outside the sensor's range or beyond its reach.
    EXPECT_TRUE(sightIrWalls(at(4000, 6400, 0),
                             {RONNY_IR_BELOW_RANGE, RONNY_IR_ABOVE_RANGE, 30, 290, 880}, kRanges)
                    .walls.empty());
    // No heading, nothing seen.
    Pose unknown = at(4000, 6400, 0);
    unknown.headingDeg.reset();
    EXPECT_TRUE(sightIrWalls(unknown, {140, 140, 140, 140, 230}, kRanges).walls.empty());
}

// The simulator's own sensor geometry (world.cpp: where a reading's ray
// starts and which way it goes) seen on the robot's map must be irRay's: a
// maze whose start area is on its east edge turns the file's grid.
TEST(IrSightings, EachRayIsTheSimulatorsBeamOnTheMap)
{
    const sim::Maze maze = test::bundledMaze("11-start-east.txt");
    const sim::RobotFrame frame(maze);
    const sim::Point entrance = sim::squareCentre(frame.toSquare(sim::kMapStart));
    const auto onMap = [&frame](sim::Point point) { return frame.toMapPose({point, 0.0}); };
    for (const double heading : {0.0, 0.7, -2.2, sim::kPi}) {
        const sim::Pose world{{entrance.x + 37.0, entrance.y - 21.0}, heading};
        const sim::MapPose mapPose = frame.toMapPose(world);
        const Pose estimate = at(mapPose.xMm, mapPose.yMm, mapPose.headingDeg);
        for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
            const sim::SensorMount &mount = sim::kIrMounts[sensor];
            const sim::Point origin = sim::robotPoint(world, mount.forwardMm, mount.leftMm);
            const double angle = world.heading - mount.angle;
            const double reading = sim::castRay(maze, origin, angle, 2000.0);
            const sim::Point hit{origin.x + reading * std::cos(angle), origin.y + reading * std::sin(angle)};
            const IrRay ray = irRay(estimate, sensor);
            SCOPED_TRACE("heading " + std::to_string(heading) + ", sensor " + std::to_string(sensor));
            EXPECT_NEAR(std::hypot(ray.dirX, ray.dirY), 1.0, 1e-9);
            EXPECT_NEAR(ray.faceXMm, onMap(origin).xMm, 1e-6);
            EXPECT_NEAR(ray.faceYMm, onMap(origin).yMm, 1e-6);
            EXPECT_NEAR(ray.faceXMm + reading * ray.dirX, onMap(hit).xMm, 1e-6);
            EXPECT_NEAR(ray.faceYMm + reading * ray.dirY, onMap(hit).yMm, 1e-6);
        }
    }
}

TEST(SeenWalls, AWallNeedsSightingsThatOutnumberTheRaysThatCrossedIt)
{
    SeenWalls walls;
    IrSightings once;
    once.walls = {{10, 15}};
    EXPECT_FALSE(walls.add(once));
    EXPECT_FALSE(walls.add(once));
    EXPECT_TRUE(walls.add(once)); // the third
    EXPECT_TRUE(walls.isWall({10, 15}));
    EXPECT_EQ(walls.count(), 1);
    IrSightings crossed;
    crossed.open = {{10, 15}};
    EXPECT_TRUE(walls.add(crossed)); // 3 against 4 x 1: no longer sure
    EXPECT_FALSE(walls.isWall({10, 15}));
    walls.clear();
    EXPECT_EQ(walls.count(), 0);
    EXPECT_FALSE(walls.isWall({40, 40}));
}

} // namespace
} // namespace ronny::pose
