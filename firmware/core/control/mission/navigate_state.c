/*
 * Navigate (2015 system section 4.1): follow mission.route, a list of
 * compass directions. Turn to the next direction, drive until a turn is
 * needed or the route ends (rolling through squares on straight stretches),
 * then continue with the follow-up state set by whoever started it
 * (control_mission_navigate).
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

/* The corner at the end of the square being started can be taken on the
 * move: a quarter turn (not a half one), and the square after the corner,
 * where the arc ends, is known to be drivable. */
static int arc_possible(const control_unit *unit, control_direction direction, uint8_t after)
{
    const control_mission *mission = &unit->mission;
    control_direction next = control_route_step(&mission->route, after);
    if (next != control_turn_left(direction) && next != control_turn_right(direction)) {
        return 0;
    }
    control_coordinate corner = control_step(mission->position, direction);
    return control_map_get(&unit->map, control_step(corner, next)) == CONTROL_CELL_NOT_WALL;
}

static void next_leg(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (mission->route_index >= mission->route.length) {
        control_mission_request(unit, (control_mission_state)mission->follow_up);
        return;
    }
    control_direction direction = control_route_step(&mission->route, mission->route_index);
    if (direction != (control_direction)mission->heading) {
        if (control_steps_arc_due(unit)) {
            control_steps_arc_phase(unit, direction);
        } else {
            control_steps_turn_phase(unit, direction);
        }
        return;
    }
    uint8_t after = (uint8_t)(mission->route_index + 1u);
    int last = after >= mission->route.length;
    int turn_next = !last && control_route_step(&mission->route, after) != direction;
    if (turn_next && arc_possible(unit, direction, after)) {
        control_steps_drive_into_arc_phase(unit, CONTROL_SPEED_KNOWN);
        return;
    }
    control_steps_drive_phase(unit, last || turn_next, CONTROL_SPEED_KNOWN);
}

/* Squares in a row found walled off before navigate gives up. */
#define NAVIGATE_MAX_BLOCKED 3u

/* The square ahead turned out walled off (the robot stands at its centre
 * with a wall right ahead): map what is seen and find another way to the
 * route's end. */
static void blocked(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    control_steps_map_here(unit);
    int found;
    if (mission->follow_up == CONTROL_MISSION_SEARCH) {
        found = control_flood_fill_to_unmapped(&unit->flood, &unit->map, mission->position, 0,
                                               &mission->route);
    } else {
        found = control_flood_fill_to_destination(&unit->flood, &unit->map, mission->position,
                                                  mission->target, &mission->route);
    }
    if (!found || ++mission->blocked > NAVIGATE_MAX_BLOCKED) {
        /* No way on: End drives home if it can and stops (at the latest
         * here, should End itself be walled in). */
        control_mission_state next =
            mission->follow_up == CONTROL_MISSION_END ? CONTROL_MISSION_DONE : CONTROL_MISSION_END;
        control_mission_request(unit, next);
        return;
    }
    control_mission_navigate(unit, (control_mission_state)mission->follow_up);
}

void control_navigate_tick(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    control_mission *mission = &unit->mission;
    if (mission->phase == CONTROL_PHASE_DRIVING && mission->tape_seen &&
        mission->follow_up == CONTROL_MISSION_SEARCH) {
        control_motion_request_stop(&unit->motion);
    }
    if (!control_steps_motion_finished(unit)) {
        return;
    }
    if (mission->phase == CONTROL_PHASE_DRIVING) {
        if (!unit->motion.advanced) {
            blocked(unit);
            return;
        }
        mission->blocked = 0;
        control_steps_advance(unit);
        ++mission->route_index;
    }
    next_leg(unit);
}

void control_mission_navigate(control_unit *unit, control_mission_state follow_up)
{
    unit->mission.follow_up = (uint8_t)follow_up;
    control_mission_request(unit, CONTROL_MISSION_NAVIGATE);
}

/* Entering NAVIGATE starts the first leg of mission.route. */
void control_navigate_enter(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    control_mission *mission = &unit->mission;
    mission->route_index = 0;
    mission->target = control_route_square(&mission->route, mission->position,
                                           mission->route.length);
    next_leg(unit);
}

/* Tape on the way to an unexplored square is the goal's: Search sees it
 * when the route ends. */
void control_navigate_tape(control_unit *unit)
{
    if (unit->mission.follow_up == CONTROL_MISSION_SEARCH) {
        unit->mission.tape_seen = 1;
    }
}
