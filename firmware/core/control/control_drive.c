/* Motor ramp, regulator output and trim; see control_drive.h. */
#include "control_drive.h"

void control_drive_init(control_drive *drive)
{
    drive->pattern = CONTROL_PATTERN_FORWARD;
    drive->requested_pattern = CONTROL_PATTERN_FORWARD;
    drive->desired_speed = 0;
    drive->current_speed = 0;
    drive->regulated = 0;
    drive->trim = 0;
    drive->left.pwm = 0;
    drive->left.direction = CONTROL_MOTOR_FORWARD;
    drive->right.pwm = 0;
    drive->right.direction = CONTROL_MOTOR_FORWARD;
}

void control_drive_request(control_drive *drive, control_drive_pattern pattern, uint8_t speed,
                           int regulated)
{
    drive->requested_pattern = (uint8_t)pattern;
    drive->desired_speed = speed;
    drive->regulated = regulated ? 1u : 0u;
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
}

int control_drive_stopped(const control_drive *drive)
{
    return drive->current_speed == 0u && drive->desired_speed == 0u;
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
        if (drive->trim > 0) {
            left = (int16_t)(left + drive->trim);
        } else {
            right = (int16_t)(right - drive->trim);
        }
    }
    drive->left.pwm = clamp_pwm(left);
    drive->left.direction = left_direction;
    drive->right.pwm = clamp_pwm(right);
    drive->right.direction = right_direction;
}

void control_drive_tick(control_drive *drive, int16_t u)
{
    ramp(drive);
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
