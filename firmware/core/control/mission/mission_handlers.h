/*
 * What the states' files share with the dispatcher (internal to the control
 * core): the handlers of every state, declared from the table in
 * mission_states.h, and the one way a handler changes state.
 */
#ifndef CONTROL_MISSION_HANDLERS_H
#define CONTROL_MISSION_HANDLERS_H

#include <stdint.h>

#include "core/control/control_unit.h"
#include "core/control/mission/mission_states.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_MISSION_DECLARE_HANDLERS(IDENT, name, enter, tick, tape) \
    void enter(control_unit *unit, uint32_t now_ms);                      \
    void tick(control_unit *unit, uint32_t now_ms);                       \
    void tape(control_unit *unit);
CONTROL_MISSION_STATES(CONTROL_MISSION_DECLARE_HANDLERS)
#undef CONTROL_MISSION_DECLARE_HANDLERS

/* Asks the dispatcher to enter `state` once the running handler returns
 * (the handler returns right after asking). */
void control_mission_request(control_unit *unit, control_mission_state state);

/* Requests NAVIGATE along mission.route, continuing with `follow_up` when
 * the route is driven (navigate_state.c). */
void control_mission_navigate(control_unit *unit, control_mission_state follow_up);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MISSION_HANDLERS_H */
