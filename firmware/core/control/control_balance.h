/*
 * Motor balance learning: an integrating part added to the PD regulator,
 * as the 2015 team proposed for motors of unequal strength (2015 system
 * section 3).
 *
 * With the 2015 loop gain (u = (KP e + KD de) >> 16) a motor mismatch m at
 * PWM v needs a steady u of about m v, which the P part only gives at a
 * steady offset e = u 65536 / KP: 3 % at PWM 230 is about 7 PWM, e = 141 mm,
 * 70 mm off the centre line. The trim (0xC9) removes such a mismatch; this
 * learns the rest.
 * While the robot drives forward with both walls usable, every 0x40 moves a
 * learned trim against the regulator's output (u > 0 slows the left motor,
 * so the left one is too fast: the learned trim goes negative). The drive
 * applies trim + learned trim (control_drive.h), in the trim's own units
 * (t v / 256), so what is learned holds at every speed and where there are
 * no walls. It is kept from power-on to power-off: a property of the robot.
 */
#ifndef CONTROL_BALANCE_H
#define CONTROL_BALANCE_H

#include <stdint.h>

#include "core/control/control_drive.h"
#include "core/control/control_regulator.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Learned trim per PWM of regulator output per 0x40, in 1/256 trim units:
 * an offset of 8 PWM is learned away in about 2.5 s of driving. */
#define CONTROL_BALANCE_LEARN_PER_PWM 8
/* The learned trim stays within this many trim units (about 12 % mismatch). */
#define CONTROL_BALANCE_LIMIT 16
/* Below this PWM the regulator's output is too coarse to learn from. */
#define CONTROL_BALANCE_MIN_SPEED 100u

/* One sensor message: moves drive->learned_trim_256 against the
 * regulator's output while driving forward, regulated, with both walls
 * usable. */
void control_balance_learn(control_drive *drive, const control_regulator *regulator);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_BALANCE_H */
