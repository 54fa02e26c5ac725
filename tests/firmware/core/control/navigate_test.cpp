// Navigate: following a route, and a route found walled off on the way.
#include <gtest/gtest.h>

#include "core/control/mission/mission_steps.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::drawMap;
using control_test::Fixture;
using control_test::kFrontWallAtCentre;
using control_test::kOpen;
using control_test::kWallMm;
using control_test::routeText;

namespace {

// Rows x = 12..16, columns y = 15..19; the robot at the start (16,16)
// facing north, heading for (13,16): straight up, or round the right side.
class Navigate : public ::testing::Test {
protected:
    void SetUp() override
    {
        drawMap(f.unit.map,
                {"#####",
                 "#...#",
                 "#.#.#",
                 "#.#.#",
                 "#...#"},
                12, 15);
        f.unit.mission.position = control_map_start();
        f.unit.mission.heading = CONTROL_NORTH;
        ASSERT_EQ(control_flood_fill_to_destination(&f.unit.flood, &f.unit.map,
                                                    f.unit.mission.position,
                                                    control_coordinate{13, 16},
                                                    &f.unit.mission.route),
                  1);
        ASSERT_EQ(routeText(f.unit.mission.route), "NNN");
        f.unit.mission.follow_up = CONTROL_MISSION_DROP_PACKAGE;
        control_mission_enter(&f.unit, CONTROL_MISSION_NAVIGATE, f.now);
    }
    void squareEnds(bool advanced, bool left, bool front, bool right)
    {
        f.sensors(left ? kWallMm : kOpen, left ? kWallMm : kOpen, right ? kWallMm : kOpen,
                  right ? kWallMm : kOpen, front ? kFrontWallAtCentre : kOpen);
        ASSERT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
        f.unit.motion.done = 1;
        f.unit.motion.advanced = advanced ? 1 : 0;
        control_mission_tick(&f.unit, f.now);
    }
    Fixture f;
};

TEST_F(Navigate, RollsThroughStraightSquaresAndStopsAtTheEnd)
{
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(f.unit.motion.stop_at_end, 0);
    squareEnds(true, true, false, true);
    EXPECT_EQ(control_position(&f.unit).x, 15);
    EXPECT_EQ(f.unit.motion.stop_at_end, 0);
    squareEnds(true, true, false, true);
    EXPECT_EQ(f.unit.motion.stop_at_end, 1); // the last square
    squareEnds(true, false, true, false);
    EXPECT_EQ(control_position(&f.unit).x, 13);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_DROP_PACKAGE);
}

TEST_F(Navigate, WalledOffRouteIsPlannedAgain)
{
    // (15,16) is unexplored in reality a wall: here it is "known" drivable
    // only in the plan, so make it unexplored and let the sensors find it.
    f.unit.map.cells[15][16] = CONTROL_CELL_UNMAPPED;
    f.unit.map.cells[14][16] = CONTROL_CELL_UNMAPPED;
    squareEnds(false, true, true, false); // a wall right ahead at once
    EXPECT_EQ(control_position(&f.unit).x, 16);
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{15, 16}), CONTROL_CELL_WALL);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(routeText(f.unit.mission.route), "EENNNWW");
    EXPECT_EQ(control_heading(&f.unit), CONTROL_EAST);
}

TEST_F(Navigate, GivesUpWhenWalledInAndEnds)
{
    f.unit.map.cells[15][16] = CONTROL_CELL_UNMAPPED;
    f.unit.map.cells[16][17] = CONTROL_CELL_WALL;
    squareEnds(false, true, true, true);
    // End takes over: from the start square its way home is the one step
    // south into the start area, driven by navigate.
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(f.unit.mission.follow_up, CONTROL_MISSION_END);
    EXPECT_EQ(routeText(f.unit.mission.route), "S");
}

} // namespace

// Known corners are taken on the move: the square into the corner hands
// over to an arc, the arc turns the heading, the next square goes on from
// where the arc left it. A half turn, or a corner whose exit is not known
// to be drivable, still stops and turns in place.
class NavigateCorners : public ::testing::Test {
protected:
    void SetUp() override
    {
        drawMap(f.unit.map,
                {"#####",
                 "#...#",
                 "#.###",
                 "#.###",
                 "#.###"},
                12, 15);
        f.unit.mission.position = control_map_start();
        f.unit.mission.heading = CONTROL_NORTH;
    }
    void navigateTo(control_coordinate target)
    {
        ASSERT_EQ(control_flood_fill_to_destination(&f.unit.flood, &f.unit.map,
                                                    f.unit.mission.position, target,
                                                    &f.unit.mission.route),
                  1);
        f.unit.mission.follow_up = CONTROL_MISSION_DROP_PACKAGE;
        control_mission_enter(&f.unit, CONTROL_MISSION_NAVIGATE, f.now);
    }
    void motionEnds()
    {
        f.unit.motion.done = 1;
        f.unit.motion.advanced = 1;
        control_mission_tick(&f.unit, f.now);
    }
    Fixture f;
};

TEST_F(NavigateCorners, TurnsWithoutStoppingThroughAKnownCorner)
{
    navigateTo(control_coordinate{13, 18});
    ASSERT_EQ(routeText(f.unit.mission.route), "NNNEE");
    motionEnds(); // (15,16)
    motionEnds(); // (14,16)
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.arc_after, 1); // into the corner (13,16)
    EXPECT_EQ(f.unit.motion.stop_at_end, 0);
    motionEnds();
    EXPECT_EQ(control_position(&f.unit).x, 13);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_ARC);
    EXPECT_EQ(control_heading(&f.unit), CONTROL_EAST);
    EXPECT_EQ(f.unit.motion.heading_deg, 90);
    motionEnds(); // the arc: no square reached
    EXPECT_EQ(control_position(&f.unit).y, 16);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.arc_after, 0);
    motionEnds(); // (13,17)
    EXPECT_EQ(f.unit.motion.stop_at_end, 1); // the last square
    motionEnds();
    EXPECT_EQ(control_position(&f.unit).y, 18);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_DROP_PACKAGE);
}

TEST_F(NavigateCorners, StopsAndTurnsInPlaceWhereTheExitIsNotKnown)
{
    f.unit.map.cells[13][17] = CONTROL_CELL_UNMAPPED; // where the corner leads
    control_route_clear(&f.unit.mission.route);
    for (control_direction step : {CONTROL_NORTH, CONTROL_NORTH, CONTROL_NORTH, CONTROL_EAST}) {
        control_route_append(&f.unit.mission.route, step);
    }
    f.unit.mission.follow_up = CONTROL_MISSION_SEARCH;
    control_mission_enter(&f.unit, CONTROL_MISSION_NAVIGATE, f.now);
    motionEnds();
    motionEnds();
    EXPECT_EQ(f.unit.motion.arc_after, 0);
    EXPECT_EQ(f.unit.motion.stop_at_end, 1);
    motionEnds();
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_ROTATE);
}
