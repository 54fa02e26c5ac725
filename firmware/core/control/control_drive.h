/*
 * The two DC motors (seed 5.1.5): 8-bit PWM plus a direction pin each.
 *
 * Speeds are never set at once: at every 500 Hz tick the current PWM speed
 * v moves CONTROL_RAMP_STEP toward the desired speed. The motor pattern
 * (forward, backward, rotate, ...) only changes while v is 0, so a change
 * of direction ramps down through standstill first.
 *
 * Per tick, with the steering u (positive slows the left motor):
 *   forward / backward, regulated   left = v - max(u, 0),  right = v - max(-u, 0)
 *   forward / backward, unregulated left = right = v
 *   rotate right          left forward v, right backward v (and mirrored)
 *   forward right / left  the inner motor at v / 2
 * Motor trim t (signed byte from 0xC9) is then added while v > 0: t > 0
 * adds t to the left motor, t < 0 adds |t| to the right motor (a negative
 * trim makes the right motor faster, user manual). Results clamp to 0..255.
 */
#ifndef CONTROL_DRIVE_H
#define CONTROL_DRIVE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_RAMP_STEP 2u /* PWM steps per 2 ms tick: 0 -> 255 in 255 ms */

typedef enum {
    CONTROL_MOTOR_FORWARD = 0,
    CONTROL_MOTOR_BACKWARD = 1
} control_motor_direction;

typedef enum {
    CONTROL_PATTERN_FORWARD = 0,
    CONTROL_PATTERN_BACKWARD = 1,
    CONTROL_PATTERN_ROTATE_RIGHT = 2, /* clockwise seen from above */
    CONTROL_PATTERN_ROTATE_LEFT = 3,
    CONTROL_PATTERN_FORWARD_RIGHT = 4,
    CONTROL_PATTERN_FORWARD_LEFT = 5
} control_drive_pattern;

typedef struct {
    uint8_t pwm;
    uint8_t direction; /* control_motor_direction */
} control_motor_output;

typedef struct {
    uint8_t pattern;           /* active control_drive_pattern */
    uint8_t requested_pattern; /* becomes active once v is 0 */
    uint8_t desired_speed;     /* PWM the ramp moves toward */
    uint8_t current_speed;     /* v: the PWM in use */
    uint8_t regulated;         /* subtract u (forward and backward only) */
    int8_t trim;
    control_motor_output left;
    control_motor_output right;
} control_drive;

void control_drive_init(control_drive *drive);

/* What to drive toward; takes effect through the ramp. */
void control_drive_request(control_drive *drive, control_drive_pattern pattern, uint8_t speed,
                           int regulated);

/* Desired speed 0 (ramp down, keep the pattern). */
void control_drive_halt(control_drive *drive);

/* Immediate standstill without the ramp (the manual dead-man). */
void control_drive_stop_now(control_drive *drive);

/* One 500 Hz tick: ramp, then compute both motor outputs from u. */
void control_drive_tick(control_drive *drive, int16_t u);

/* 1 when v and the desired speed are both 0. */
int control_drive_stopped(const control_drive *drive);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_DRIVE_H */
