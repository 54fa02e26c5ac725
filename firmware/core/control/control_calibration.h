/*
 * The control unit's calibration (core/calibration/calibration_block.h):
 * the facts of one robot the control unit would otherwise take from
 * compile-time constants. The fields are the protocol table's
 * RONNY_CONTROL_CALIBRATION_FIELDS; their defaults are exactly those
 * constants, so a robot with a blank or damaged EEPROM drives as before.
 *
 *   rotation_units_per_degree     0x41 rotation units per true degree, in
 *                                 1/256 (CONTROL_ROTATION_UNITS_PER_DEGREE_256,
 *                                 256: one unit is one degree). Every heading
 *                                 the unit turns to is counted in true
 *                                 degrees: a robot whose units are 0.86 deg
 *                                 (298) turns 105 units for a quarter turn.
 *   brake_mm_per_100_pwm          CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM (6)
 *   brake_lead_mm                 CONTROL_BRAKE_LEAD_MM (4)
 *   rotate_brake_deg_per_100_pwm  CONTROL_ROTATE_BRAKE_DEG_PER_100_PWM (10)
 *   arc_lag_mm                    CONTROL_ARC_LAG_MM (30)
 *   motor_trim                    CONTROL_TRIM_DEFAULT (4): the trim at
 *                                 power-on (0xC9 still changes it until the
 *                                 next power-on)
 *   start_pressed_level           CONTROL_START_PRESSED_LEVEL (0): PD0's
 *                                 level while the start button is pressed
 */
#ifndef CONTROL_CALIBRATION_H
#define CONTROL_CALIBRATION_H

#include <stdint.h>

#include "core/calibration/calibration_block.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The level of PD0 while the start button is pressed, unless calibrated.
 * The 2015 code waits while PD0 is high and starts on low; the schematic
 * draws a pull-down and the module to +5 V, which would be the reverse.
 * Only the robot can say: docs/bring-up.md. */
#define CONTROL_START_PRESSED_LEVEL 0

extern const calibration_layout control_calibration_layout;

/* A field's default (field 1..RONNY_CONTROL_CAL_COUNT). */
int16_t control_calibration_default(ronny_control_calibration_field field);

/* A field's value in use; the default for a NULL block. */
int16_t control_calibration_get(const calibration_block *block, ronny_control_calibration_field field);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_CALIBRATION_H */
