/* Motor ramp, regulator output and trim; see control_drive.h. */
#include "core/control/control_drive.h"

void control_drive_init(control_drive *drive)
{
    drive->pattern = CONTROL_PATTERN_FORWARD;
    drive->requested_pattern = CONTROL_PATTERN_FORWARD;
    drive->desired_speed = 0;
    drive->current_speed = 0;
    drive->regulated = 0;
    drive->trim = CONTROL_TRIM_DEFAULT;
    drive->learned_trim_256 = 0;
    drive->left.pwm = 0;
    drive->left.direction = CONTROL_MOTOR_FORWARD;
    drive->right.pwm = 0;
    drive->right.direction = CONTROL_MOTOR_FORWARD;
    drive->left_speed_256 = 0;
    drive->right_speed_256 = 0;
    drive->brake_ticks_left = 0;
}

void control_drive_request(control_drive *drive, control_drive_pattern pattern, uint8_t speed,
                           int regulated)
{
    drive->requested_pattern = (uint8_t)pattern;
    drive->desired_speed = speed;
    drive->regulated = regulated ? 1u : 0u;
    drive->brake_ticks_left = 0; /* the operator drives again */
}

void control_drive_halt(control_drive *drive)
{
    drive->desired_speed = 0;
}

void control_drive_stop_now(control_drive *drive)
{
    drive->desired_speed = 0;
    drive->current_speed = 0;
    drive->left.pwm = 0;
    drive->right.pwm = 0;
    drive->brake_ticks_left = 0;
}

/* The reverse PWM that brings a motor at this speed to rest in exactly
 * CONTROL_BRAKE_MS (see control_drive.h), rounded. */
static control_motor_output brake_pulse(int32_t speed_256)
{
    control_motor_output pulse;
    int32_t magnitude = speed_256 < 0 ? -speed_256 : speed_256;
    /* speed_256 is in 1/256 PWM: divide by 256 * 1024, rounding. int32_t
     * constants, since int is 16 bits on the AVR. */
    const int32_t scale = (int32_t)256 * 1024;
    int32_t pwm = (magnitude * CONTROL_BRAKE_PWM_PER_1024 + scale / 2) / scale;
    pulse.pwm = (uint8_t)(pwm > 255 ? 255 : pwm);
    pulse.direction = speed_256 > 0 ? CONTROL_MOTOR_BACKWARD : CONTROL_MOTOR_FORWARD;
    return pulse;
}

void control_drive_brake(control_drive *drive)
{
    drive->desired_speed = 0;
    drive->current_speed = 0;
    drive->left = brake_pulse(drive->left_speed_256);
    drive->right = brake_pulse(drive->right_speed_256);
    drive->brake_ticks_left = CONTROL_BRAKE_TICKS;
}

int control_drive_stopped(const control_drive *drive)
{
    return drive->current_speed == 0u && drive->desired_speed == 0u &&
           drive->brake_ticks_left == 0u;
}

/* The speed the ramp heads for: 0 while a pattern change waits. */
static uint8_t ramp_target(const control_drive *drive)
{
    return drive->pattern == drive->requested_pattern ? drive->desired_speed : 0u;
}

static void ramp(control_drive *drive)
{
    if (drive->current_speed == 0u) {
        drive->pattern = drive->requested_pattern;
    }
    uint8_t target = ramp_target(drive);
    uint8_t v = drive->current_speed;
    if (v < target) {
        unsigned gap = (unsigned)target - v;
        v = (uint8_t)(gap > CONTROL_RAMP_STEP ? v + CONTROL_RAMP_STEP : target);
    } else if (v > target) {
        unsigned gap = (unsigned)v - target;
        v = (uint8_t)(gap > CONTROL_RAMP_STEP ? v - CONTROL_RAMP_STEP : target);
    }
    drive->current_speed = v;
}

int16_t control_drive_trim_pwm(int32_t trim_256, uint8_t speed)
{
    const int32_t divisor = (int32_t)256 * 256;
    int32_t product = trim_256 * speed;
    int32_t quotient = product / divisor;
    return (int16_t)((product % divisor != 0 && product < 0) ? quotient - 1 : quotient);
}

static uint8_t clamp_pwm(int16_t value)
{
    if (value < 0) {
        return 0;
    }
    return value > 255 ? 255u : (uint8_t)value;
}

static void set_outputs(control_drive *drive, int16_t left, uint8_t left_direction,
                        int16_t right, uint8_t right_direction)
{
    if (drive->current_speed > 0u) {
        int16_t trim_pwm = control_drive_trim_pwm(
            (int32_t)drive->trim * 256 + drive->learned_trim_256, drive->current_speed);
        left = (int16_t)(left + trim_pwm);
        right = (int16_t)(right - trim_pwm);
    }
    drive->left.pwm = clamp_pwm(left);
    drive->left.direction = left_direction;
    drive->right.pwm = clamp_pwm(right);
    drive->right.direction = right_direction;
}

static int32_t signed_pwm(const control_motor_output *output)
{
    return output->direction == CONTROL_MOTOR_BACKWARD ? -(int32_t)output->pwm
                                                       : (int32_t)output->pwm;
}

/* One tick of the motor's lag under the output it now gets: the speed
 * moves toward the PWM by (1 - exp(-tick / tau)) of the difference. The
 * product stays below 2^31: |difference| <= 2 * 255 * 256. */
static void follow_motor(int32_t *speed_256, const control_motor_output *output)
{
    int32_t difference = signed_pwm(output) * 256 - *speed_256;
    *speed_256 += difference * ((int32_t)65536 - CONTROL_MOTOR_LAG_KEEP_65536) / (int32_t)65536;
}

static void follow_motors(control_drive *drive)
{
    follow_motor(&drive->left_speed_256, &drive->left);
    follow_motor(&drive->right_speed_256, &drive->right);
}

/* Both motor outputs for the active pattern at v and steering u. */
static void pattern_outputs(control_drive *drive, int16_t u)
{
    int16_t v = drive->current_speed;
    const uint8_t fwd = CONTROL_MOTOR_FORWARD, back = CONTROL_MOTOR_BACKWARD;
    switch (drive->pattern) {
    case CONTROL_PATTERN_FORWARD:
        if (!drive->regulated) {
            u = 0;
        }
        set_outputs(drive, (int16_t)(v - (u > 0 ? u : 0)), fwd, (int16_t)(v - (u < 0 ? -u : 0)),
                    fwd);
        break;
    case CONTROL_PATTERN_BACKWARD:
        if (!drive->regulated) {
            u = 0;
        }
        set_outputs(drive, (int16_t)(v - (u > 0 ? u : 0)), back, (int16_t)(v - (u < 0 ? -u : 0)),
                    back);
        break;
    case CONTROL_PATTERN_ROTATE_RIGHT:
        set_outputs(drive, v, fwd, v, back);
        break;
    case CONTROL_PATTERN_ROTATE_LEFT:
        set_outputs(drive, v, back, v, fwd);
        break;
    case CONTROL_PATTERN_FORWARD_RIGHT:
        set_outputs(drive, v, fwd, (int16_t)(v / 2), fwd);
        break;
    case CONTROL_PATTERN_FORWARD_LEFT:
        set_outputs(drive, (int16_t)(v / 2), fwd, v, fwd);
        break;
    default:
        set_outputs(drive, 0, fwd, 0, fwd);
        break;
    }
}

void control_drive_tick(control_drive *drive, int16_t u)
{
    if (drive->brake_ticks_left > 0u) {
        /* The reverse pulse set by control_drive_brake holds; the tick after
         * its last one computes PWM 0 from v = 0 below. */
        drive->brake_ticks_left--;
    } else {
        ramp(drive);
        pattern_outputs(drive, u);
    }
    follow_motors(drive);
}
