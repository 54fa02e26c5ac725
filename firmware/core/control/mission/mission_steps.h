/*
 * Building blocks shared by the mission states (internal to the control
 * core; not part of its public interface): turning to a compass direction,
 * driving one square, arriving at a square's centre and mapping it, the
 * claw. None of them changes state: that is the states' business
 * (mission_handlers.h), so these files stay below the state table.
 */
#ifndef CONTROL_MISSION_STEPS_H
#define CONTROL_MISSION_STEPS_H

#include <stdint.h>

#include "core/control/control_unit.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Wall thresholds at a square's centre. A side sensor pair both at most
 * CONTROL_SIDE_WALL_MM sees the neighbouring square as wall (an open side
 * reads above the 304 mm range). The front sensor reads 230 mm for a wall
 * at the edge of this square and 630 mm for one at the far edge of the next
 * square; below 300 mm it is this square's. */
#define CONTROL_SIDE_WALL_MM 300u
#define CONTROL_FRONT_WALL_MM 300u

/* Sub-steps of Search, Navigate and Return (mission.phase); the
 * building blocks below leave the phase to their caller. */
enum {
    CONTROL_PHASE_TURNING = 0,
    CONTROL_PHASE_DRIVING = 1
};

/* Rotates to face `direction`: quarter turns from the heading the motion
 * layer holds (control_motion.h), measured by odometry. */
void control_steps_face(control_unit *unit, control_direction direction);

/* Starts the square ahead in the current heading at a cruise PWM
 * (CONTROL_SPEED_CRUISE exploring, CONTROL_SPEED_KNOWN on known squares). */
void control_steps_drive_square(control_unit *unit, int stop_at_end, uint8_t cruise_pwm);

/* The same, entering the caller's TURNING or DRIVING phase. */
void control_steps_turn_phase(control_unit *unit, control_direction direction);
void control_steps_drive_phase(control_unit *unit, int stop_at_end, uint8_t cruise_pwm);

/* Known corners taken on the move (control_motion.h, arc): the square
 * into the corner, handing over before its centre, and the arc after it
 * to face `direction`, a quarter turn from the heading. Both in the
 * caller's DRIVING and TURNING phase. */
void control_steps_drive_into_arc_phase(control_unit *unit, uint8_t cruise_pwm);
void control_steps_arc_phase(control_unit *unit, control_direction direction);

/* 1 when the square just finished handed over to an arc. */
static inline int control_steps_arc_due(const control_unit *unit)
{
    return unit->motion.arc_after != 0u;
}

/* The square just driven is reached: updates the position, sends 0x30. */
void control_steps_advance(control_unit *unit);

/* Maps the square the robot stands on: drivable, plus the walls its
 * sensors see ahead, left and right (0x33 / 0x34 for what is news). */
void control_steps_map_here(control_unit *unit);

/* 1 when the square next to the robot in `direction` is not known as wall. */
int control_steps_open(const control_unit *unit, control_direction direction);

/* 1 once the running motion primitive has finished: takes its `done`, so
 * the next call says 0 until the next primitive finishes. */
static inline int control_steps_motion_finished(control_unit *unit)
{
    if (!unit->motion.done) {
        return 0;
    }
    unit->motion.done = 0;
    return 1;
}

/* Claw position (pulse width) through the io. */
void control_steps_claw(control_unit *unit, uint16_t pulse_us);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MISSION_STEPS_H */
