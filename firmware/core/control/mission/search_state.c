/*
 * Search (2015 system section 4.1): explore until the goal's tape.
 *
 * At the centre of every square the robot maps it and decides:
 *   1. the tape was crossed on the way in: this is the goal -> Return;
 *   2. the square was explored before: flood fill to the nearest
 *      unexplored square and navigate there;
 *   3. straight ahead if possible, else left, else right;
 *   4. else the same flood fill. Nothing left to explore -> End.
 * "Possible" means the neighbouring square is not known as wall.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

static void explore_elsewhere(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    control_drive_halt(&unit->drive);
    if (!control_flood_fill_to_unmapped(&unit->flood, &unit->map, mission->position, 0,
                                        &mission->route)) {
        control_mission_request(unit, CONTROL_MISSION_END);
        return;
    }
    control_mission_navigate(unit, CONTROL_MISSION_SEARCH);
}

static void goal_found(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    control_drive_halt(&unit->drive);
    mission->goal = mission->position;
    mission->goal_found = 1;
    control_report_goal(&unit->reporter, mission->goal);
    control_mission_request(unit, CONTROL_MISSION_RETURN);
}

/* The square ahead in a direction, once driven into, needs a stop when it
 * is already explored (rule 2 will send the robot elsewhere). */
static void drive_on(control_unit *unit)
{
    control_coordinate next =
        control_step(unit->mission.position, (control_direction)unit->mission.heading);
    control_steps_drive_phase(unit,
                               control_map_get(&unit->map, next) == CONTROL_CELL_NOT_WALL, CONTROL_SPEED_CRUISE);
}

static void decide(control_unit *unit, int explored_before)
{
    control_mission *mission = &unit->mission;
    control_direction heading = (control_direction)mission->heading;
    control_steps_map_here(unit);
    if (mission->tape_seen) {
        mission->tape_seen = 0;
        goal_found(unit);
    } else if (explored_before) {
        explore_elsewhere(unit);
    } else if (control_steps_open(unit, heading)) {
        drive_on(unit);
    } else if (control_steps_open(unit, control_turn_left(heading))) {
        control_steps_turn_phase(unit, control_turn_left(heading));
    } else if (control_steps_open(unit, control_turn_right(heading))) {
        control_steps_turn_phase(unit, control_turn_right(heading));
    } else {
        explore_elsewhere(unit);
    }
}

void control_search_enter(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    /* Arrived from Enter maze or Navigate: this square is new. */
    decide(unit, 0);
}

void control_search_tick(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    control_mission *mission = &unit->mission;
    if (mission->phase == CONTROL_PHASE_DRIVING && mission->tape_seen) {
        control_motion_request_stop(&unit->motion);
    }
    if (!control_steps_motion_finished(unit)) {
        return;
    }
    if (mission->phase == CONTROL_PHASE_TURNING) {
        drive_on(unit);
        return;
    }
    if (!unit->motion.advanced) {
        /* A wall right ahead: still in this square, decide again. */
        decide(unit, 0);
        return;
    }
    control_steps_advance(unit);
    int explored_before =
        control_map_get(&unit->map, mission->position) == CONTROL_CELL_NOT_WALL;
    decide(unit, explored_before);
}

/* Only the goal's tape lies inside the maze. */
void control_search_tape(control_unit *unit)
{
    unit->mission.tape_seen = 1;
}
