/*
 * The mission phase the PC is told: 0x37 mission_phase with the square the
 * robot is in (its map position), sent on every change of phase and in
 * answer to 0xCC (request_mission_phase). The phases are the protocol's
 * (RONNY_MISSION_PHASES); this file maps the control unit's state onto
 * them:
 *
 *   manual mode                     MANUAL
 *   the mission state               its phase (IDLE, ENTER_MAZE, ... DONE)
 *   NAVIGATE                        the phase it serves, by its follow-up
 *                                   state: to DROP_PACKAGE it is
 *                                   NAVIGATE_TO_GOAL, to GRAB_PACKAGE it is
 *                                   still RETURN, else the follow-up's own
 *   ABORTED                         ABORTED_<reason> (mission.abort_reason)
 *
 * Every input of the unit (control_unit.c) ends with control_phase_update,
 * so a change is reported in the call that made it, within the 2 ms of a
 * tick. A report the bus refused is tried again at the next input.
 */
#ifndef CONTROL_PHASE_H
#define CONTROL_PHASE_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* control_phase_report.sent before the first report. */
#define CONTROL_PHASE_NONE ((uint8_t)RONNY_MISSION_PHASE_COUNT)

typedef struct {
    uint8_t sent; /* the phase the PC was last told, or CONTROL_PHASE_NONE */
} control_phase_report;

struct control_unit;

void control_phase_init(control_phase_report *report);

/* The phase the unit is in now. */
ronny_mission_phase control_phase_now(const struct control_unit *unit);

/* Sends the phase when it differs from the one last sent (from the first
 * switch position on: until then the unit has no mode). */
void control_phase_update(struct control_unit *unit);

/* Sends the phase now (the PC asked). */
void control_phase_send(struct control_unit *unit);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_PHASE_H */
