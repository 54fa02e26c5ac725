/*
 * The two motors' PWM (Timer0, phase-correct, OC0A left and OC0B right)
 * and direction pins, changed so that a pulse never runs the wrong way.
 *
 * Timer0 takes a new OCR0x only at TOP (the datasheet's double buffering in
 * the PWM modes), but a direction pin changes at once. Writing both at any
 * moment, as a reverse (the active brake) does, would run the rest of the
 * old duty's pulse backwards: up to one 6.5 ms period of the old drive
 * against the motion, which made the brake's reverse pulse up to a fifth
 * stronger than control_drive.h computed it and turned a short manual tap
 * the wrong way. So a direction changes only while its output is low and
 * the old duty has no pulse left before the new OCR takes over:
 *
 *   counting up, output low    (past the old duty's end; low through TOP
 *                               until the new duty's start): at once
 *   otherwise                  at the next end of a pulse (the compare
 *                               interrupt with the output low), or at
 *                               BOTTOM with the output low (duty 0)
 *
 * The duty itself is written at once, as before (taken at TOP).
 */
#ifndef RONNY_MOTOR_OUTPUTS_H
#define RONNY_MOTOR_OUTPUTS_H

#include <stdint.h>

/* Pins and Timer0: both motors stopped, forward. */
void motor_outputs_init(void);

/* directions: CONTROL_MOTOR_FORWARD or CONTROL_MOTOR_BACKWARD. */
void motor_outputs_set(uint8_t left_pwm, uint8_t left_direction, uint8_t right_pwm,
                       uint8_t right_direction);

#endif /* RONNY_MOTOR_OUTPUTS_H */
