/*
 * The mission's dispatcher: calls the current state's handlers (the table
 * in mission_states.h) and applies the state changes they request.
 *
 * Handlers never enter a state themselves. They request one
 * (control_mission_request) and return; the dispatcher enters it and,
 * should that entry request yet another state, goes on in a loop. So the
 * call depth stays that of one handler (no recursion on the chip), and one
 * call does a bounded amount of work: a chain of entries that starts no
 * motion is a few entries long (search -> end -> navigate, say), and a
 * longer one waits for the next tick.
 */
#include "core/control/mission/mission.h"

#include "core/control/mission/mission_handlers.h"

/* More entries in a row than there are states means states that hand over
 * without driving; the rest of such a chain is left to the next tick. */
#define MAX_ENTRIES_PER_CALL CONTROL_MISSION_STATE_COUNT

const char *control_mission_state_name(control_mission_state state)
{
    switch (state) {
#define NAME_CASE(IDENT, name, enter, tick, tape) \
    case CONTROL_MISSION_##IDENT:                 \
        return name;
        CONTROL_MISSION_STATES(NAME_CASE)
#undef NAME_CASE
    default:
        return "?";
    }
}

void control_mission_init(control_mission *mission)
{
    mission->state = CONTROL_MISSION_IDLE;
    mission->requested = CONTROL_MISSION_NO_REQUEST;
    mission->follow_up = CONTROL_MISSION_IDLE;
    mission->phase = 0;
    mission->heading = CONTROL_NORTH;
    /* Behind the start tape, in the start area. */
    mission->position = control_map_start_area();
    mission->goal = control_map_start();
    mission->goal_found = 0;
    mission->abort_reason = CONTROL_ABORT_MANUAL_SWITCH;
    mission->tape_seen = 0;
    mission->backing_up = 0;
    mission->route_index = 0;
    mission->blocked = 0;
    mission->target = mission->position;
    control_route_clear(&mission->route);
    control_route_clear(&mission->plan);
    control_route_clear(&mission->trail);
}

void control_mission_ignore_tape(control_unit *unit)
{
    (void)unit;
}

void control_mission_request(control_unit *unit, control_mission_state state)
{
    unit->mission.requested = (uint8_t)state;
}

static void call_enter(control_unit *unit, control_mission_state state, uint32_t now_ms)
{
    switch (state) {
#define ENTER_CASE(IDENT, name, enter, tick, tape) \
    case CONTROL_MISSION_##IDENT:                  \
        enter(unit, now_ms);                       \
        break;
        CONTROL_MISSION_STATES(ENTER_CASE)
#undef ENTER_CASE
    default:
        break;
    }
}

static void apply_requests(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    for (uint8_t entries = 0;
         entries < MAX_ENTRIES_PER_CALL && mission->requested != CONTROL_MISSION_NO_REQUEST;
         ++entries) {
        control_mission_state state = (control_mission_state)mission->requested;
        mission->requested = CONTROL_MISSION_NO_REQUEST;
        mission->state = (uint8_t)state;
        mission->phase = 0;
        unit->motion.done = 0;
        call_enter(unit, state, now_ms);
    }
}

void control_mission_enter(control_unit *unit, control_mission_state state, uint32_t now_ms)
{
    control_mission_request(unit, state);
    apply_requests(unit, now_ms);
}

void control_mission_start(control_unit *unit, uint32_t now_ms)
{
    control_map_init(&unit->map);
    control_mission_init(&unit->mission);
    control_motion_init(&unit->motion, &unit->calibration);
    control_mission_enter(unit, CONTROL_MISSION_ENTER_MAZE, now_ms);
}

int control_mission_running(const control_mission *mission)
{
    return mission->state != CONTROL_MISSION_IDLE && mission->state != CONTROL_MISSION_DONE &&
           mission->state != CONTROL_MISSION_ABORTED;
}

static void stop_in(control_unit *unit, control_mission_state state)
{
    unit->mission.state = (uint8_t)state;
    unit->mission.requested = CONTROL_MISSION_NO_REQUEST;
    unit->motion.kind = CONTROL_MOTION_IDLE;
    unit->motion.done = 0;
    control_drive_stop_now(&unit->drive);
}

void control_mission_abort(control_unit *unit, control_abort_reason reason)
{
    unit->mission.abort_reason = (uint8_t)reason;
    stop_in(unit, CONTROL_MISSION_ABORTED);
}

void control_mission_stand_by(control_unit *unit)
{
    stop_in(unit, CONTROL_MISSION_IDLE);
}

void control_mission_tape(control_unit *unit, uint32_t now_ms)
{
    switch ((control_mission_state)unit->mission.state) {
#define TAPE_CASE(IDENT, name, enter, tick, tape) \
    case CONTROL_MISSION_##IDENT:                 \
        tape(unit);                               \
        break;
        CONTROL_MISSION_STATES(TAPE_CASE)
#undef TAPE_CASE
    default:
        break;
    }
    apply_requests(unit, now_ms);
}

void control_mission_tick(control_unit *unit, uint32_t now_ms)
{
    if (unit->mission.requested != CONTROL_MISSION_NO_REQUEST) {
        /* The rest of a chain cut short by MAX_ENTRIES_PER_CALL. */
        apply_requests(unit, now_ms);
        return;
    }
    switch ((control_mission_state)unit->mission.state) {
#define TICK_CASE(IDENT, name, enter, tick, tape) \
    case CONTROL_MISSION_##IDENT:                 \
        tick(unit, now_ms);                       \
        break;
        CONTROL_MISSION_STATES(TICK_CASE)
#undef TICK_CASE
    default:
        break;
    }
    apply_requests(unit, now_ms);
}
