// Return: optimistic estimate versus the known way, re-planning, backing up.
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

// Rows x = 12..16, columns y = 15..19. Goal G = (13,16), start S = (16,16).
// Known way home round the right side: 7 squares; the unexplored (15,16)
// promises 3.
class Return : public ::testing::Test {
protected:
    void SetUp() override
    {
        drawMap(f.unit.map,
                {"#####",
                 "#...#",
                 "#.#.#",
                 "#?#.#",
                 "#...#"},
                12, 15);
        f.unit.mission.goal = control_coordinate{13, 16};
        f.unit.mission.goal_found = 1;
        f.unit.mission.position = f.unit.mission.goal;
        f.unit.mission.heading = CONTROL_SOUTH;
    }
    void start() { control_mission_enter(&f.unit, CONTROL_MISSION_RETURN, f.now); }
    // The square being driven is reached, the sensors seeing these walls.
    void arrive(bool left, bool front, bool right)
    {
        f.sensors(left ? kWallMm : kOpen, left ? kWallMm : kOpen, right ? kWallMm : kOpen,
                  right ? kWallMm : kOpen, front ? kFrontWallAtCentre : kOpen);
        f.unit.mission.phase = CONTROL_PHASE_DRIVING;
        f.unit.motion.done = 1;
        f.unit.motion.advanced = 1;
        control_mission_tick(&f.unit, f.now);
    }
    void turned()
    {
        ASSERT_EQ(f.unit.motion.kind, CONTROL_MOTION_ROTATE);
        f.unit.motion.done = 1;
        control_mission_tick(&f.unit, f.now);
    }
    Fixture f;
};

TEST_F(Return, EqualEstimateDrivesTheKnownWay)
{
    f.unit.map.cells[15][16] = CONTROL_CELL_WALL;
    start();
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(f.unit.mission.follow_up, CONTROL_MISSION_GRAB_PACKAGE);
    EXPECT_EQ(routeText(f.unit.mission.route), "EESSSWW");
}

TEST_F(Return, ShorterEstimateFollowsTheOptimisticPlan)
{
    start();
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_RETURN);
    EXPECT_EQ(routeText(f.unit.mission.plan), "SSS");
    EXPECT_EQ(routeText(f.unit.mission.trail), "S");
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.stop_at_end, 0); // the plan goes straight on
}

TEST_F(Return, PlanStillOpenIsKept)
{
    start();
    arrive(true, false, true); // (14,16): (15,16) ahead is open
    EXPECT_EQ(control_position(&f.unit).x, 14);
    EXPECT_EQ(routeText(f.unit.mission.plan), "SSS");
    EXPECT_EQ(routeText(f.unit.mission.trail), "SS");
    arrive(true, false, true); // (15,16) mapped drivable on the way
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{15, 16}), CONTROL_CELL_NOT_WALL);
    arrive(false, true, false); // (16,16): home
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_GRAB_PACKAGE);
}

TEST_F(Return, BlockedPlanBacksUpTowardTheGoalAndTakesTheNewPlan)
{
    start();
    arrive(true, true, true); // (14,16): a wall ahead at (15,16)
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{15, 16}), CONTROL_CELL_WALL);
    // The new estimate from the goal is the known way; (14,16) is not on it.
    EXPECT_EQ(routeText(f.unit.mission.plan), "EESSSWW");
    EXPECT_EQ(f.unit.mission.backing_up, 1);
    EXPECT_EQ(control_heading(&f.unit), CONTROL_NORTH);
    turned();
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.stop_at_end, 1);
    arrive(false, true, true); // back at the goal (13,16)
    EXPECT_EQ(control_position(&f.unit).x, 13);
    EXPECT_EQ(control_position(&f.unit).y, 16);
    EXPECT_EQ(f.unit.mission.backing_up, 0);
    EXPECT_EQ(control_heading(&f.unit), CONTROL_EAST);
    EXPECT_EQ(routeText(f.unit.mission.trail), "E");
}

TEST_F(Return, ReachingTheStartGrabsThePackage)
{
    f.unit.mission.position = control_coordinate{15, 16};
    f.unit.map.cells[15][16] = CONTROL_CELL_NOT_WALL;
    f.unit.mission.heading = CONTROL_SOUTH;
    f.unit.mission.state = CONTROL_MISSION_RETURN;
    control_flood_fill_home_optimistic(&f.unit.flood, &f.unit.map, f.unit.mission.goal,
                                       &f.unit.mission.plan);
    arrive(false, true, false);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_GRAB_PACKAGE);
    EXPECT_EQ(control_heading(&f.unit), CONTROL_SOUTH);
}

} // namespace
