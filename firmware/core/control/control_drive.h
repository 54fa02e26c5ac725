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
 * Motor trim t (signed byte from 0xC9) is then applied while v > 0 as the
 * 2015 code meant it: t_pwm = floor(t v / 256) is added to the left motor
 * and taken off the right one (a negative trim makes the right motor
 * faster, user manual). 2015 cast v to a signed byte first, which turned
 * the trim round for v >= 128; here v stays unsigned. The learned trim of
 * control_balance.h adds to t. Results clamp to 0..255.
 *
 * Active brake (the manual dead-man): cutting the PWM alone lets the robot
 * coast for as long as the motors' lag takes to die out (a first-order lag
 * of CONTROL_MOTOR_TIME_CONSTANT_MS: about 230 ms from full speed down to
 * a standstill). Instead each motor gets a reverse pulse for exactly
 * CONTROL_BRAKE_MS and then 0. A first-order motor at speed s driven with
 * the reverse PWM p follows -p + (s + p) exp(-t / tau); it reaches 0 at
 * t = CONTROL_BRAKE_MS when p = s / (exp(CONTROL_BRAKE_MS / tau) - 1), and
 * then stays at rest with PWM 0. The speed s is not measured: the drive
 * follows each motor's speed with the same lag model from the PWM it gave
 * (in PWM units, so the motors' unknown gain cancels out). The pulse is
 * sized for that speed, so it ends at standstill instead of driving the
 * robot backwards, also when the dead-man fires while still accelerating.
 */
#ifndef CONTROL_DRIVE_H
#define CONTROL_DRIVE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_RAMP_STEP 5u /* PWM steps per 2 ms tick, as 2015: 0 -> 135 in 54 ms */
/* The trim at power-on: +4 gives left +2 / right -2 at PWM 135, the trim the
 * 2015 robot really drove with (its -5 through the signed-byte defect). */
#define CONTROL_TRIM_DEFAULT 4
#define CONTROL_DRIVE_TICK_MS 2u

/* Time constant of the first-order lag from PWM to wheel speed of the 50:1
 * micro gear motors, and the part of a speed difference left after one
 * tick: 65536 * exp(-CONTROL_DRIVE_TICK_MS / CONTROL_MOTOR_TIME_CONSTANT_MS). */
#define CONTROL_MOTOR_TIME_CONSTANT_MS 40u
#define CONTROL_MOTOR_LAG_KEEP_65536 62340

/* Length of the active brake's reverse pulse: the shortest whole number of
 * ticks above tau * ln 2 (27.7 ms), so the reverse PWM it needs is never
 * more than the speed it stops and always fits in 0..255. The reverse PWM
 * per unit of speed, 1024 / (exp(CONTROL_BRAKE_MS / tau) - 1). */
#define CONTROL_BRAKE_MS 28u
#define CONTROL_BRAKE_TICKS (CONTROL_BRAKE_MS / CONTROL_DRIVE_TICK_MS)
#define CONTROL_BRAKE_PWM_PER_1024 1010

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
    int16_t learned_trim_256; /* control_balance.h, in 1/256 trim units */
    control_motor_output left;
    control_motor_output right;
    /* Each motor's speed as the lag model follows it, in 1/256 PWM units,
     * positive forward. */
    int32_t left_speed_256;
    int32_t right_speed_256;
    uint8_t brake_ticks_left; /* reverse pulse still running (0: none) */
} control_drive;

void control_drive_init(control_drive *drive);

/* What to drive toward; takes effect through the ramp. */
void control_drive_request(control_drive *drive, control_drive_pattern pattern, uint8_t speed,
                           int regulated);

/* Desired speed 0 (ramp down, keep the pattern). */
void control_drive_halt(control_drive *drive);

/* Immediate PWM 0 without the ramp (cancels a running brake). */
void control_drive_stop_now(control_drive *drive);

/* The manual dead-man: v to 0 at once and the active brake, a reverse
 * pulse on each motor for CONTROL_BRAKE_MS sized from its followed speed,
 * then PWM 0. A new request cancels the brake. */
void control_drive_brake(control_drive *drive);

/* One 500 Hz tick: ramp, then compute both motor outputs from u. */
void control_drive_tick(control_drive *drive, int16_t u);

/* The trim's share of the PWM at speed v: floor(trim v / 256), with the
 * trim in 1/256 units (trim 256 + learned). */
int16_t control_drive_trim_pwm(int32_t trim_256, uint8_t speed);

/* 1 when v and the desired speed are both 0 and no brake pulse runs. */
int control_drive_stopped(const control_drive *drive);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_DRIVE_H */
