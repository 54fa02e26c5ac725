/* The mission's state switch: entries and ticks per state; see control_mission.h. */
#include "control_mission.h"

#include "control_mission_steps.h"

const char *control_mission_state_name(control_mission_state state)
{
    switch (state) {
    case CONTROL_MISSION_IDLE:
        return "idle";
    case CONTROL_MISSION_ENTER_MAZE:
        return "enter_maze";
    case CONTROL_MISSION_SEARCH:
        return "search";
    case CONTROL_MISSION_NAVIGATE:
        return "navigate";
    case CONTROL_MISSION_RETURN:
        return "return";
    case CONTROL_MISSION_GRAB_PACKAGE:
        return "grab_package";
    case CONTROL_MISSION_DROP_PACKAGE:
        return "drop_package";
    case CONTROL_MISSION_END:
        return "end";
    case CONTROL_MISSION_DONE:
        return "done";
    default:
        return "?";
    }
}

void control_mission_init(control_mission *mission)
{
    mission->state = CONTROL_MISSION_IDLE;
    mission->follow_up = CONTROL_MISSION_IDLE;
    mission->phase = 0;
    mission->heading = CONTROL_NORTH;
    /* Behind the start tape, in the start area. */
    mission->position = control_map_start_area();
    mission->goal = control_map_start();
    mission->goal_found = 0;
    mission->tape_seen = 0;
    mission->backing_up = 0;
    mission->route_index = 0;
    mission->blocked = 0;
    mission->target = mission->position;
    control_route_clear(&mission->route);
    control_route_clear(&mission->plan);
    control_route_clear(&mission->trail);
}

void control_steps_enter(control_unit *unit, control_mission_state state, uint32_t now_ms)
{
    unit->mission.state = (uint8_t)state;
    unit->mission.phase = 0;
    unit->motion.done = 0;
    switch (state) {
    case CONTROL_MISSION_ENTER_MAZE:
        control_enter_maze_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_SEARCH:
        control_search_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_NAVIGATE:
        control_navigate_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_RETURN:
        control_return_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_GRAB_PACKAGE:
        control_package_grab_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_DROP_PACKAGE:
        control_package_drop_enter(unit, now_ms);
        break;
    case CONTROL_MISSION_END:
        control_end_enter(unit, now_ms);
        break;
    default: /* IDLE, DONE: stand still */
        unit->motion.kind = CONTROL_MOTION_IDLE;
        control_drive_halt(&unit->drive);
        break;
    }
}

void control_mission_start(control_unit *unit, uint32_t now_ms)
{
    control_map_init(&unit->map);
    control_mission_init(&unit->mission);
    control_motion_init(&unit->motion);
    control_steps_enter(unit, CONTROL_MISSION_ENTER_MAZE, now_ms);
}

void control_mission_abort(control_unit *unit)
{
    unit->mission.state = CONTROL_MISSION_IDLE;
    unit->motion.kind = CONTROL_MOTION_IDLE;
    unit->motion.done = 0;
    control_drive_stop_now(&unit->drive);
}

void control_mission_tape(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (mission->state == CONTROL_MISSION_ENTER_MAZE) {
        control_enter_maze_tape(unit);
    } else if (mission->state == CONTROL_MISSION_SEARCH ||
               (mission->state == CONTROL_MISSION_NAVIGATE &&
                mission->follow_up == CONTROL_MISSION_SEARCH)) {
        /* Only the goal's tape lies inside the maze. */
        mission->tape_seen = 1;
    }
}

void control_mission_tick(control_unit *unit, uint32_t now_ms)
{
    switch (unit->mission.state) {
    case CONTROL_MISSION_ENTER_MAZE:
        control_enter_maze_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_SEARCH:
        control_search_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_NAVIGATE:
        control_navigate_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_RETURN:
        control_return_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_GRAB_PACKAGE:
        control_package_grab_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_DROP_PACKAGE:
        control_package_drop_tick(unit, now_ms);
        break;
    case CONTROL_MISSION_END:
        control_end_tick(unit, now_ms);
        break;
    default:
        break;
    }
}
