// What the IR sensors say about the squares around the robot
// (ir_sightings.hpp, seen_walls.hpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "pose/ir_sightings.hpp"
#include "pose/seen_walls.hpp"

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
