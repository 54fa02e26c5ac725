// Search decisions at every kind of junction (2015 system section 4.1).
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

class Search : public ::testing::Test {
protected:
    void SetUp() override
    {
        f.unit.mission.state = CONTROL_MISSION_SEARCH;
        f.unit.mission.position = control_coordinate{10, 10};
        f.unit.mission.heading = CONTROL_NORTH;
        // The robot came from the south: that square is explored.
        f.unit.map.cells[11][10] = CONTROL_CELL_NOT_WALL;
    }
    // Walls the sensors see at the centre of the square.
    void see(bool left, bool front, bool right)
    {
        f.sensors(left ? kWallMm : kOpen, left ? kWallMm : kOpen, right ? kWallMm : kOpen,
                  right ? kWallMm : kOpen, front ? kFrontWallAtCentre : kOpen);
    }
    // Arriving from Enter maze or Navigate: Search decides at once.
    void decideHere() { control_mission_enter(&f.unit, CONTROL_MISSION_SEARCH, f.now); }
    control_direction heading() const { return control_heading(&f.unit); }
    Fixture f;
};

TEST_F(Search, CorridorGoesStraight)
{
    see(true, false, true);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_NORTH);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.stop_at_end, 0); // the square ahead is new: roll on
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_SEARCH);
}

TEST_F(Search, FourWayJunctionGoesStraight)
{
    see(false, false, false);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_NORTH);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
}

TEST_F(Search, LeftBranchWithStraightOpenGoesStraight)
{
    see(false, false, true);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_NORTH);
}

TEST_F(Search, RightBranchWithStraightOpenGoesStraight)
{
    see(true, false, false);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_NORTH);
}

TEST_F(Search, TJunctionTurnsLeft)
{
    see(false, true, false);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_WEST);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_ROTATE);
    EXPECT_EQ(f.unit.motion.target, -90); // a quarter turn anticlockwise
}

TEST_F(Search, LeftCornerTurnsLeft)
{
    see(false, true, true);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_WEST);
}

TEST_F(Search, RightCornerTurnsRight)
{
    see(true, true, false);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_EAST);
    EXPECT_EQ(f.unit.motion.target, 90);
}

TEST_F(Search, AfterTheTurnTheSquareAheadIsDriven)
{
    see(true, true, false);
    decideHere();
    f.unit.motion.done = 1; // the rotation finished
    control_mission_tick(&f.unit, f.now);
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.mission.phase, CONTROL_PHASE_DRIVING);
}

TEST_F(Search, KnownWallsCountLikeSeenWalls)
{
    // The sensors see nothing on the left, but the map knows a wall there.
    f.unit.map.cells[10][9] = CONTROL_CELL_WALL;
    see(false, true, false);
    decideHere();
    EXPECT_EQ(heading(), CONTROL_EAST);
}

TEST_F(Search, DeadEndNavigatesToTheNearestUnexploredSquare)
{
    // Behind: (11,10) explored, (12,10) still unexplored.
    f.unit.map.cells[11][9] = CONTROL_CELL_WALL;
    f.unit.map.cells[11][11] = CONTROL_CELL_WALL;
    see(true, true, true);
    decideHere();
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(f.unit.mission.follow_up, CONTROL_MISSION_SEARCH);
    EXPECT_EQ(routeText(f.unit.mission.route), "SS");
    EXPECT_EQ(heading(), CONTROL_SOUTH);
    EXPECT_EQ(f.unit.motion.target, 180);
}

TEST_F(Search, NothingLeftToExploreEnds)
{
    f.unit.map.cells[11][9] = CONTROL_CELL_WALL;
    f.unit.map.cells[11][11] = CONTROL_CELL_WALL;
    f.unit.map.cells[12][10] = CONTROL_CELL_WALL;
    see(true, true, true);
    decideHere();
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_END);
    EXPECT_EQ(control_goal(&f.unit, nullptr), 0);
}

TEST_F(Search, ArrivingInAnExploredSquareLooksForUnexploredOnes)
{
    // Driving north into (9,10), which was explored before; (9,11) unexplored.
    drawMap(f.unit.map, {"#.?", "#.#"}, 9, 9);
    f.unit.map.cells[8][10] = CONTROL_CELL_WALL;
    f.unit.mission.phase = CONTROL_PHASE_DRIVING;
    f.unit.motion.done = 1;
    f.unit.motion.advanced = 1;
    see(true, true, false);
    control_mission_tick(&f.unit, f.now);
    EXPECT_EQ(control_position(&f.unit).x, 9);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_NAVIGATE);
    EXPECT_EQ(routeText(f.unit.mission.route), "E");
}

TEST_F(Search, ASquareKnownAheadIsApproachedToAStop)
{
    f.unit.map.cells[9][10] = CONTROL_CELL_NOT_WALL;
    see(true, false, true);
    decideHere();
    EXPECT_EQ(f.unit.motion.kind, CONTROL_MOTION_SQUARE);
    EXPECT_EQ(f.unit.motion.stop_at_end, 1);
}

TEST_F(Search, TapeOnTheWayInIsTheGoal)
{
    f.unit.mission.phase = CONTROL_PHASE_DRIVING;
    f.unit.motion.kind = CONTROL_MOTION_SQUARE;
    f.tape();
    EXPECT_EQ(f.unit.mission.tape_seen, 1);
    control_mission_tick(&f.unit, f.now);
    EXPECT_EQ(f.unit.motion.stop_at_end, 1); // the goal's centre: stop there
    f.unit.motion.done = 1;
    f.unit.motion.advanced = 1;
    see(true, false, true);
    f.rec.frames.clear();
    control_mission_tick(&f.unit, f.now);
    control_coordinate goal{0, 0};
    ASSERT_EQ(control_goal(&f.unit, &goal), 1);
    EXPECT_EQ(goal.x, 9);
    EXPECT_EQ(goal.y, 10);
    const auto goals = f.rec.framesWith(RONNY_HDR_MAPPED_GOAL);
    ASSERT_EQ(goals.size(), 1u);
    EXPECT_EQ(goals[0].bytes, (std::vector<uint8_t>{0x35, 9, 10}));
    EXPECT_NE(control_state(&f.unit), CONTROL_MISSION_SEARCH);
}

TEST_F(Search, AWallRightAheadMeansStillInThisSquare)
{
    // The square north was expected, but a wall came up in its first half:
    // the robot never left (10,10); it decides there again, wall mapped.
    f.unit.mission.phase = CONTROL_PHASE_DRIVING;
    f.unit.motion.done = 1;
    f.unit.motion.advanced = 0;
    see(true, true, false);
    f.rec.frames.clear();
    control_mission_tick(&f.unit, f.now);
    EXPECT_EQ(control_position(&f.unit).x, 10);
    EXPECT_EQ(control_position(&f.unit).y, 10);
    EXPECT_EQ(f.rec.framesWith(RONNY_HDR_POSITION).size(), 0u);
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{9, 10}), CONTROL_CELL_WALL);
    EXPECT_EQ(heading(), CONTROL_EAST);
}

TEST_F(Search, TapeOutsideSearchIsNotAGoal)
{
    f.unit.mission.state = CONTROL_MISSION_RETURN;
    f.tape();
    EXPECT_EQ(f.unit.mission.tape_seen, 0);
}

} // namespace
