/*
 * The autonomous mission (digest section 3, seed 5.1.3 and figure 5).
 *
 * Main states in order, never going back:
 *   ENTER_MAZE -> SEARCH -> RETURN -> GRAB_PACKAGE -> (NAVIGATE) ->
 *   DROP_PACKAGE -> END -> DONE
 * with NAVIGATE in between as often as needed; whoever starts NAVIGATE sets
 * the follow-up state it continues with when the route is driven.
 *
 * The 2015 code ran each state as a blocking loop; here every state is a
 * small state of its own that is advanced by control_mission_tick (500 Hz)
 * and reacts when the running motion primitive reports `done`.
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
#ifndef CONTROL_MISSION_H
#define CONTROL_MISSION_H

#include <stdint.h>

#include "control_compass.h"
#include "control_route.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    CONTROL_MISSION_IDLE = 0,        /* waiting for the start button */
    CONTROL_MISSION_ENTER_MAZE = 1,
    CONTROL_MISSION_SEARCH = 2,
    CONTROL_MISSION_NAVIGATE = 3,
    CONTROL_MISSION_RETURN = 4,
    CONTROL_MISSION_GRAB_PACKAGE = 5,
    CONTROL_MISSION_DROP_PACKAGE = 6,
    CONTROL_MISSION_END = 7,
    CONTROL_MISSION_DONE = 8,        /* stopped in the start area */
    CONTROL_MISSION_STATE_COUNT = 9
} control_mission_state;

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
    uint8_t follow_up;       /* state after NAVIGATE */
    uint8_t phase;           /* step inside the state */
    uint8_t heading;         /* control_direction */
    control_coordinate position;
    control_coordinate goal;
    uint8_t goal_found;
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
void control_mission_start(struct control_unit *unit, uint32_t now_ms);
void control_mission_abort(struct control_unit *unit);
void control_mission_tape(struct control_unit *unit);
void control_mission_tick(struct control_unit *unit, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MISSION_H */
