/*
 * The autonomous mission (2015 system section 4.1).
 *
 * Main states in order, never going back:
 *   ENTER_MAZE -> SEARCH -> RETURN -> GRAB_PACKAGE -> (NAVIGATE) ->
 *   DROP_PACKAGE -> END -> DONE
 * or ABORTED from any of them (the stall watch, control_stall.h), and
 * with NAVIGATE in between as often as needed; whoever starts NAVIGATE sets
 * the follow-up state it continues with when the route is driven.
 *
 * The 2015 code ran each state as a blocking loop; here every state is a
 * small state of its own that is advanced by control_mission_tick (500 Hz)
 * and reacts when the running motion primitive reports `done`. As in 2015,
 * a state leaves by naming the next state and returning: the dispatcher
 * (mission.c) enters it, so no state's code calls another's. The states are
 * listed once, in mission_states.h; each has its file (<state>_state.c),
 * and what they share without changing state is in mission_steps.h.
 *
 * Search, at the centre of every square: map it (drivable, walls seen
 * front/left/right); the goal's tape seen on the way in ends the search;
 * a square that was already explored means "flood fill to the nearest
 * unexplored square and navigate there"; else straight if possible, else
 * left, else right, else that same flood fill. Nothing left to explore:
 * END (drive home and stop, goal not found).
 *
 * Return: compare the optimistic estimate home (home_optimistic, unexplored
 * counted drivable) with the known way (to_destination through explored
 * squares). Equal: navigate the known way. Otherwise follow the optimistic
 * plan one square at a time, mapping each square and re-estimating from the
 * goal; when the plan got blocked, adopt the new estimate and, if the robot
 * is not on it, back up the way it came (toward the goal) until it stands
 * on a square of the new plan.
 */
#ifndef CONTROL_MISSION_MISSION_H
#define CONTROL_MISSION_MISSION_H

#include <stdint.h>

#include "core/control/control_compass.h"
#include "core/control/control_route.h"
#include "core/control/control_stall.h"
#include "core/control/mission/mission_states.h"

#ifdef __cplusplus
extern "C" {
#endif

/* CONTROL_MISSION_IDLE, CONTROL_MISSION_ENTER_MAZE, ... in the order of
 * mission_states.h. */
typedef enum {
#define CONTROL_MISSION_ENUM_ENTRY(IDENT, name, enter, tick, tape) CONTROL_MISSION_##IDENT,
    CONTROL_MISSION_STATES(CONTROL_MISSION_ENUM_ENTRY)
#undef CONTROL_MISSION_ENUM_ENTRY
    CONTROL_MISSION_STATE_COUNT
} control_mission_state;

/* mission.requested when no state change is pending. */
#define CONTROL_MISSION_NO_REQUEST ((uint8_t)CONTROL_MISSION_STATE_COUNT)

/* Distance from the start tape to the start square's centre. */
#define CONTROL_ENTER_AFTER_TAPE_MM 200
/* Enter maze ends here even if the tape was never seen. */
#define CONTROL_ENTER_MAX_MM 600
/* Grab package: the pause in the start area before the claw closes (2015). */
#define CONTROL_GRAB_LOAD_MS 500u
/* Drop package: reverse to put the claw at the goal's centre, then on to
 * the centre of the previous square. */
#define CONTROL_DROP_FIRST_MM 100
#define CONTROL_DROP_SECOND_MM 300

typedef struct {
    uint8_t state;           /* control_mission_state */
    uint8_t requested;       /* state to enter next, or CONTROL_MISSION_NO_REQUEST */
    uint8_t follow_up;       /* state after NAVIGATE */
    uint8_t phase;           /* step inside the state */
    uint8_t heading;         /* control_direction */
    control_coordinate position;
    control_coordinate goal;
    uint8_t goal_found;
    uint8_t abort_reason;    /* control_abort_reason, for ABORTED */
    uint8_t tape_seen;       /* goal/start tape crossed since the last centre */
    uint8_t backing_up;      /* return: the square being driven is a back-up step */
    uint8_t route_index;     /* navigate: steps already driven */
    uint8_t blocked;         /* navigate: squares in a row found walled off */
    control_coordinate target; /* navigate: where the route ends */
    control_route route;     /* navigate */
    control_route plan;      /* return: optimistic route from the goal home */
    control_route trail;     /* return: steps driven since leaving the goal */
} control_mission;

/* Name for logs ("search"); "?" out of range. */
const char *control_mission_state_name(control_mission_state state);

struct control_unit;

void control_mission_init(control_mission *mission);
/* A fresh map and mission, entering ENTER_MAZE. */
void control_mission_start(struct control_unit *unit, uint32_t now_ms);
/* 1 from the start until DONE or ABORTED. */
int control_mission_running(const control_mission *mission);
/* Stops a running mission where it is, motors stopped at once: ABORTED,
 * for `reason`. */
void control_mission_abort(struct control_unit *unit, control_abort_reason reason);
/* Back to IDLE, motors stopped at once (the switch was moved). */
void control_mission_stand_by(struct control_unit *unit);
/* The current state's TAPE and TICK handlers, then the state changes they
 * requested. */
void control_mission_tape(struct control_unit *unit, uint32_t now_ms);
void control_mission_tick(struct control_unit *unit, uint32_t now_ms);
/* Enters `state` now (phase 0), then the state changes its entry requests.
 * For whoever runs the mission (start, tests); a state's handler requests
 * instead (mission_handlers.h), so that no handler calls another. */
void control_mission_enter(struct control_unit *unit, control_mission_state state,
                           uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MISSION_MISSION_H */
