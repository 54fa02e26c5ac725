/* The mission phase reported to the PC; see control_phase.h. */
#include "core/control/control_phase.h"

#include "core/control/control_unit.h"

void control_phase_init(control_phase_report *report)
{
    report->sent = CONTROL_PHASE_NONE;
}

static ronny_mission_phase abort_phase(uint8_t reason)
{
    switch (reason) {
    case CONTROL_ABORT_COLLISION:
        return RONNY_PHASE_ABORTED_COLLISION;
    case CONTROL_ABORT_STALL:
        return RONNY_PHASE_ABORTED_STALL;
    default:
        return RONNY_PHASE_ABORTED_MANUAL_SWITCH;
    }
}

/* The phase of every state but NAVIGATE. */
static ronny_mission_phase phase_of_state(uint8_t state, uint8_t reason)
{
    switch (state) {
    case CONTROL_MISSION_ENTER_MAZE:
        return RONNY_PHASE_ENTER_MAZE;
    case CONTROL_MISSION_SEARCH:
        return RONNY_PHASE_SEARCH;
    case CONTROL_MISSION_RETURN:
        return RONNY_PHASE_RETURN;
    case CONTROL_MISSION_GRAB_PACKAGE:
        return RONNY_PHASE_GRAB_PACKAGE;
    case CONTROL_MISSION_DROP_PACKAGE:
        return RONNY_PHASE_DROP_PACKAGE;
    case CONTROL_MISSION_END:
        return RONNY_PHASE_END;
    case CONTROL_MISSION_DONE:
        return RONNY_PHASE_DONE;
    case CONTROL_MISSION_ABORTED:
        return abort_phase(reason);
    default:
        return RONNY_PHASE_IDLE;
    }
}

/* Navigate is reported as what it serves, named by its follow-up state. */
static ronny_mission_phase phase_of_navigate(uint8_t follow_up)
{
    switch (follow_up) {
    case CONTROL_MISSION_DROP_PACKAGE:
        return RONNY_PHASE_NAVIGATE_TO_GOAL;
    case CONTROL_MISSION_GRAB_PACKAGE:
        return RONNY_PHASE_RETURN; /* the way home; the package after it */
    default:
        return phase_of_state(follow_up, 0); /* SEARCH or END */
    }
}

ronny_mission_phase control_phase_now(const control_unit *unit)
{
    if (unit->mode == CONTROL_MODE_MANUAL) {
        return RONNY_PHASE_MANUAL;
    }
    const control_mission *mission = &unit->mission;
    if (mission->state == CONTROL_MISSION_NAVIGATE) {
        return phase_of_navigate(mission->follow_up);
    }
    return phase_of_state(mission->state, mission->abort_reason);
}

void control_phase_send(control_unit *unit)
{
    ronny_mission_phase phase = control_phase_now(unit);
    if (control_report_phase(&unit->reporter, (uint8_t)phase, unit->mission.position)) {
        unit->phase.sent = (uint8_t)phase;
    }
}

void control_phase_update(control_unit *unit)
{
    /* Before the first switch position nothing is known to report. */
    if (unit->mode_reported && (uint8_t)control_phase_now(unit) != unit->phase.sent) {
        control_phase_send(unit);
    }
}
