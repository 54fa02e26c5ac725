/* Motion primitives finished by odometry and the front sensor; see control_motion.h. */
#include "core/control/control_motion.h"

#include "core/control/control_calibration.h"
#include "protocol/ronny_protocol.h"

/* After a rotation's brake the wheels rest; look again after this. */
#define ROTATE_SETTLE_MS 20u

/* The largest odometry step between two front readings taken as one. */
#define FRONT_STEP_MAX_MM 60

enum { ROTATE_HALTING = 0, ROTATE_TURNING = 1, ROTATE_SETTLING = 2 };
enum { STRAIGHT_DRIVING = 0, STRAIGHT_BRAKING = 1 };

/* A calibrated value of the motion layer. */
static int32_t tuned(const control_motion *motion, ronny_control_calibration_field field)
{
    return control_calibration_get(motion->calibration, field);
}

static int32_t arc_lag_mm(const control_motion *motion)
{
    return tuned(motion, RONNY_CONTROL_CAL_ARC_LAG_MM);
}

void control_motion_init(control_motion *motion, const calibration_block *calibration)
{
    motion->calibration = calibration;
    motion->odometry_mm = 0;
    motion->rotation_units = 0;
    motion->rotation_deg = 0;
    motion->front_mm = RONNY_IR_ABOVE_RANGE;
    motion->front_at_mm = 0;
    motion->front_step_mm = 0;
    motion->heading_deg = 0;
    motion->heading_16 = 0;
    motion->kind = CONTROL_MOTION_IDLE;
    motion->done = 0;
    motion->advanced = 0;
    motion->stop_at_end = 0;
    motion->arc_after = 0;
    motion->arc_carry = 0;
    motion->arc_sign = 0;
    motion->cruise = CONTROL_SPEED_CRUISE;
    motion->phase = 0;
    motion->start_mm = 0;
    motion->target = 0;
    motion->until_ms = 0;
}

/* Division rounding toward minus infinity, so a heading is the same
 * whole degree on either side of zero. divisor > 0. */
static int32_t floor_div(int32_t value, int32_t divisor)
{
    int32_t quotient = value / divisor;
    if (value % divisor != 0 && value < 0) {
        quotient--;
    }
    return quotient;
}

void control_motion_odometry(control_motion *motion, int8_t distance_mm, int8_t rotation_deg)
{
    motion->odometry_mm += distance_mm;
    /* 0x41 counts counter-clockwise (the 2015 sign); the heading here turns
     * the way the compass does, clockwise. */
    motion->rotation_units -= rotation_deg;
    motion->rotation_deg =
        floor_div(motion->rotation_units * 256, tuned(motion, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE));
}

void control_motion_front(control_motion *motion, uint16_t front_mm)
{
    motion->front_mm = front_mm;
    /* One 40 ms step is at most ~45 mm at full speed; a longer gap (the
     * first reading, a pause of the sensor unit) says nothing about it. */
    int32_t step = motion->odometry_mm - motion->front_at_mm;
    if (step > FRONT_STEP_MAX_MM || step < -FRONT_STEP_MAX_MM) {
        step = 0;
    }
    motion->front_step_mm = step;
    motion->front_at_mm = motion->odometry_mm;
}

uint16_t control_motion_front_now(const control_motion *motion)
{
    if (motion->front_mm == RONNY_IR_ABOVE_RANGE) {
        return motion->front_mm;
    }
    int32_t since = motion->odometry_mm - motion->front_at_mm;
    int32_t now = (int32_t)motion->front_mm - since - motion->front_step_mm / 2;
    if (motion->front_mm == RONNY_IR_BELOW_RANGE || now < 1) {
        return RONNY_IR_BELOW_RANGE;
    }
    /* Reversing away from a wall cannot make it read as out of range. */
    return now >= (int32_t)RONNY_IR_ABOVE_RANGE ? (uint16_t)(RONNY_IR_ABOVE_RANGE - 1u)
                                                : (uint16_t)now;
}

#define LEARN_DIVISOR 8
#define FINE_PER_DEG 16

void control_motion_learn_heading(control_motion *motion, const control_regulator *regulator,
                                  const control_drive *drive)
{
    int driving_forward = drive->pattern == CONTROL_PATTERN_FORWARD && drive->current_speed > 0u &&
                          (motion->kind == CONTROL_MOTION_SQUARE ||
                           motion->kind == CONTROL_MOTION_STRAIGHT);
    if (!driving_forward ||
        regulator->usable_sides != (CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT)) {
        return;
    }
    motion->heading_16 += (motion->rotation_deg * FINE_PER_DEG - motion->heading_16) / LEARN_DIVISOR;
    int32_t rounding = motion->heading_16 >= 0 ? FINE_PER_DEG / 2 : -(FINE_PER_DEG / 2);
    motion->heading_deg = (motion->heading_16 + rounding) / FINE_PER_DEG;
}

static int16_t limit(int32_t u, uint8_t speed)
{
    int32_t most = speed / 2;
    if (u > most) {
        return (int16_t)most;
    }
    return (int16_t)(u < -most ? -most : u);
}

/* The heading the arc should have reached after `travelled` mm of it. */
static int32_t arc_heading(const control_motion *motion, int32_t travelled)
{
    int32_t turned = travelled * CONTROL_ARC_DEG_PER_MM_1024 / 1024;
    if (turned < 0) {
        turned = 0;
    } else if (turned > 90) {
        turned = 90;
    }
    return motion->target - motion->arc_sign * (90 - turned);
}

/* The inner wheel slowed by the arc's share, plus the heading hold toward
 * where the arc should be by now. */
static int16_t arc_steering(const control_motion *motion, const control_drive *drive)
{
    int32_t feed = (int32_t)drive->current_speed * CONTROL_ARC_STEER_256 / 256;
    int32_t behind = motion->rotation_deg -
                     arc_heading(motion, control_motion_travelled(motion) - arc_lag_mm(motion));
    int32_t u = -motion->arc_sign * feed + behind * CONTROL_HEADING_HOLD_PWM_PER_DEG;
    return limit(u, drive->current_speed);
}

int16_t control_motion_steering(const control_motion *motion, const control_regulator *regulator,
                                const control_drive *drive)
{
    if (!drive->regulated) {
        return 0;
    }
    int forward = drive->pattern == CONTROL_PATTERN_FORWARD;
    if (motion->kind == CONTROL_MOTION_ARC) {
        return arc_steering(motion, drive);
    }
    if (forward && regulator->usable_sides != 0u) {
        return control_regulator_output(regulator, drive->current_speed);
    }
    /* Turned too far clockwise: forward, slow the left motor (u > 0);
     * reversing, the right one (u < 0). */
    int32_t u = (motion->rotation_deg - motion->heading_deg) * CONTROL_HEADING_HOLD_PWM_PER_DEG;
    return limit(forward ? u : -u, drive->current_speed);
}

static void begin(control_motion *motion, control_motion_kind kind)
{
    motion->kind = (uint8_t)kind;
    motion->arc_after = 0;
    motion->arc_carry = 0;
    motion->done = 0;
    motion->phase = 0;
    motion->start_mm = motion->odometry_mm;
}

static void finish(control_motion *motion)
{
    motion->advanced = 1;
    motion->kind = CONTROL_MOTION_IDLE;
    motion->done = 1;
}

int32_t control_motion_travelled(const control_motion *motion)
{
    return motion->odometry_mm - motion->start_mm;
}

void control_motion_square(control_motion *motion, control_drive *drive, int stop_at_end,
                          uint8_t cruise_pwm)
{
    int after_arc = motion->arc_carry;
    begin(motion, CONTROL_MOTION_SQUARE);
    if (after_arc) {
        /* Driven already: the arc ended this far into the square. */
        motion->start_mm -= CONTROL_ARC_RADIUS_MM - arc_lag_mm(motion);
    }
    motion->stop_at_end = stop_at_end ? 1u : 0u;
    motion->cruise = cruise_pwm;
    control_drive_request(drive, CONTROL_PATTERN_FORWARD, cruise_pwm, 1);
}

void control_motion_rotate_to(control_motion *motion, control_drive *drive,
                              int32_t heading_deg)
{
    begin(motion, CONTROL_MOTION_ROTATE);
    motion->target = heading_deg;
    motion->heading_deg = heading_deg;
    motion->heading_16 = heading_deg * 16;
    control_drive_halt(drive);
}

void control_motion_square_into_arc(control_motion *motion, control_drive *drive,
                                    uint8_t cruise_pwm)
{
    control_motion_square(motion, drive, 0, cruise_pwm);
    motion->arc_after = 1;
}

void control_motion_arc(control_motion *motion, control_drive *drive, int clockwise)
{
    begin(motion, CONTROL_MOTION_ARC);
    motion->arc_sign = clockwise ? 1 : -1;
    motion->target = motion->heading_deg + motion->arc_sign * 90;
    motion->heading_deg = motion->target;
    motion->heading_16 = motion->target * 16;
    control_drive_request(drive, CONTROL_PATTERN_FORWARD, CONTROL_SPEED_ARC, 1);
}

void control_motion_straight(control_motion *motion, control_drive *drive, int32_t distance_mm,
                             uint8_t pwm)
{
    begin(motion, CONTROL_MOTION_STRAIGHT);
    motion->target = distance_mm;
    motion->cruise = pwm;
    control_drive_request(drive,
                          distance_mm >= 0 ? CONTROL_PATTERN_FORWARD : CONTROL_PATTERN_BACKWARD, pwm,
                          1);
}

void control_motion_wait(control_motion *motion, control_drive *drive, uint32_t now_ms,
                         uint32_t duration_ms)
{
    begin(motion, CONTROL_MOTION_WAIT);
    motion->until_ms = now_ms + duration_ms;
    control_drive_halt(drive);
}

void control_motion_request_stop(control_motion *motion)
{
    motion->stop_at_end = 1;
}

/* Speed that brings the robot to a halt `remaining` units from here. */
static uint8_t taper(int32_t remaining, int32_t per_unit, uint8_t creep, uint8_t top)
{
    if (remaining <= 0) {
        return creep;
    }
    int32_t speed = creep + remaining * per_unit;
    return speed > top ? top : (uint8_t)speed;
}

/* Millimetres until the front wall puts the robot at a square's centre
 * (0 once it is closer than that); -1 when the front sensor sees no wall
 * that closes this square (none, or one a square farther). */
static int32_t front_remaining(const control_motion *motion)
{
    uint16_t front = control_motion_front_now(motion);
    if (front == RONNY_IR_ABOVE_RANGE) {
        return -1;
    }
    int32_t remaining = (int32_t)front - CONTROL_SQUARE_FRONT_END_MM;
    int32_t expected = CONTROL_SQUARE_MM - control_motion_travelled(motion);
    if (remaining >= expected + CONTROL_FRONT_SAME_SQUARE_MM) {
        return -1;
    }
    return remaining < 0 ? 0 : remaining;
}

/* A square that ends with a stop, `remaining` mm from its centre: cruise
 * speed, then the active brake where it stops the robot there. */
/* 1 when the active brake, started now, stops the robot within `remaining` mm. */
static int brake_due(const control_motion *motion, const control_drive *drive, int32_t remaining)
{
    return remaining <= (int32_t)drive->current_speed * tuned(motion, RONNY_CONTROL_CAL_BRAKE_MM_PER_100_PWM) / 100 +
                            tuned(motion, RONNY_CONTROL_CAL_BRAKE_LEAD_MM);
}

static void square_stop_tick(control_motion *motion, control_drive *drive, int32_t remaining)
{
    if (brake_due(motion, drive, remaining)) {
        control_drive_brake(drive);
        finish(motion);
        return;
    }
    control_drive_request(drive, CONTROL_PATTERN_FORWARD, motion->cruise, 1);
}

/* A square into an arc: it ends where the arc must begin, by odometry or,
 * with the corner's far wall in view, by that wall; on the way it slows to
 * the arc's speed. */
static void arc_approach_tick(control_motion *motion, control_drive *drive, int32_t travelled,
                              int32_t to_wall)
{
    int32_t expected = CONTROL_SQUARE_MM - travelled;
    int32_t lag = arc_lag_mm(motion);
    int32_t remaining = expected - CONTROL_ARC_RADIUS_MM - lag;
    /* A reading far closer than the corner's far wall is one taken before
     * a turn in place had ended: not this wall. */
    int plausible = to_wall >= 0 && to_wall > expected - CONTROL_ARC_WALL_SLACK_MM;
    if (plausible && to_wall - CONTROL_ARC_RADIUS_MM - lag < remaining) {
        remaining = to_wall - CONTROL_ARC_RADIUS_MM - lag;
    }
    if (remaining <= 0) {
        finish(motion);
        motion->arc_after = 1;
        return;
    }
    control_drive_request(drive, CONTROL_PATTERN_FORWARD,
                          remaining <= CONTROL_ARC_SLOW_MM && motion->cruise > CONTROL_SPEED_ARC
                              ? CONTROL_SPEED_ARC
                              : motion->cruise,
                          1);
}

/* The wheels follow the steering a lag's distance late, so the arc the
 * robot drives begins and ends that much after the steering's: the steering
 * stops after a quarter circle, and the robot, then a lag's distance short
 * of the exit, is carried on by the lag and the next square's heading hold. */
static void arc_tick(control_motion *motion)
{
    if (control_motion_travelled(motion) >= CONTROL_ARC_LENGTH_MM) {
        finish(motion);
        motion->arc_carry = 1;
    }
}

/* A square ends at its centre: CONTROL_SQUARE_MM by odometry, or where the
 * front wall says so. Once the front sensor sees the wall that closes this
 * square, the wall decides: the square ends when the reading drops below
 * 230 mm (early, as in 2015, or up to CONTROL_SQUARE_FRONT_GRACE_MM
 * late), so the odometry's error since the last wall does not carry on. */
static void square_tick(control_motion *motion, control_drive *drive)
{
    int32_t travelled = control_motion_travelled(motion);
    int32_t to_wall = front_remaining(motion);
    int wall_ahead = to_wall >= 0;
    int front_close = wall_ahead && to_wall == 0;
    int32_t length = CONTROL_SQUARE_MM + (wall_ahead ? CONTROL_SQUARE_FRONT_GRACE_MM : 0);
    if (motion->stop_at_end) {
        motion->arc_after = 0; /* asked to halt: no arc after all */
    }
    if (motion->arc_after) {
        arc_approach_tick(motion, drive, travelled, to_wall);
        return;
    }
    if (front_close && travelled < CONTROL_SQUARE_MM / 2) {
        /* Never drive on into a wall: still the centre the square began at. */
        control_drive_halt(drive);
        finish(motion);
        motion->advanced = 0;
        return;
    }
    if (travelled >= length || front_close) {
        if (motion->stop_at_end || wall_ahead) {
            control_drive_halt(drive);
        }
        finish(motion);
        return;
    }
    if (wall_ahead || motion->stop_at_end) {
        square_stop_tick(motion, drive, wall_ahead ? to_wall : CONTROL_SQUARE_MM - travelled);
        return;
    }
    control_drive_request(drive, CONTROL_PATTERN_FORWARD, motion->cruise, 1);
}

/* How fast the wheels really turn, in PWM units: the drive's model of the
 * motors' lag, not the PWM just commanded. A turn that has only begun
 * coasts hardly at all, so a small correction is not cut before the wheels
 * move. */
static int32_t wheel_speed_pwm(const control_drive *drive)
{
    int32_t left = drive->left_speed_256 < 0 ? -drive->left_speed_256 : drive->left_speed_256;
    int32_t right = drive->right_speed_256 < 0 ? -drive->right_speed_256 : drive->right_speed_256;
    return (left + right) / 512;
}

static void rotate_tick(control_motion *motion, control_drive *drive, uint32_t now_ms)
{
    int32_t remaining = motion->target - motion->rotation_deg;
    int32_t magnitude = remaining < 0 ? -remaining : remaining;
    switch (motion->phase) {
    case ROTATE_HALTING:
        control_drive_halt(drive);
        if (control_drive_stopped(drive)) { /* also the end of a brake pulse */
            motion->phase = ROTATE_TURNING;
        }
        break;
    case ROTATE_TURNING:
        if (magnitude <= CONTROL_ROTATE_TOLERANCE_DEG +
                             wheel_speed_pwm(drive) * tuned(motion, RONNY_CONTROL_CAL_ROTATE_BRAKE_DEG_PER_100_PWM) / 100) {
            control_drive_brake(drive);
            motion->phase = ROTATE_SETTLING;
            motion->until_ms = now_ms + ROTATE_SETTLE_MS;
            break;
        }
        control_drive_request(drive,
                              remaining > 0 ? CONTROL_PATTERN_ROTATE_RIGHT
                                            : CONTROL_PATTERN_ROTATE_LEFT,
                              taper(magnitude, CONTROL_TAPER_PWM_PER_DEG,
                                    CONTROL_SPEED_ROTATE_CREEP, CONTROL_SPEED_ROTATE),
                              0);
        break;
    default: /* settling: correct an overshoot, else done */
        if (!control_drive_stopped(drive) || (int32_t)(now_ms - motion->until_ms) < 0) {
            break;
        }
        if (magnitude > CONTROL_ROTATE_TOLERANCE_DEG) {
            motion->phase = ROTATE_TURNING;
        } else {
            finish(motion);
        }
        break;
    }
}

static void straight_tick(control_motion *motion, control_drive *drive)
{
    int32_t travelled = control_motion_travelled(motion);
    int32_t remaining = motion->target >= 0 ? motion->target - travelled
                                            : travelled - motion->target;
    if (motion->phase == STRAIGHT_BRAKING) {
        if (control_drive_stopped(drive)) {
            finish(motion);
        }
        return;
    }
    if (brake_due(motion, drive, remaining)) {
        control_drive_brake(drive);
        motion->phase = STRAIGHT_BRAKING;
        return;
    }
    control_drive_request(drive,
                          motion->target >= 0 ? CONTROL_PATTERN_FORWARD
                                              : CONTROL_PATTERN_BACKWARD,
                          motion->cruise, 1);
}

void control_motion_tick(control_motion *motion, control_drive *drive, uint32_t now_ms)
{
    switch (motion->kind) {
    case CONTROL_MOTION_SQUARE:
        square_tick(motion, drive);
        break;
    case CONTROL_MOTION_ROTATE:
        rotate_tick(motion, drive, now_ms);
        break;
    case CONTROL_MOTION_STRAIGHT:
        straight_tick(motion, drive);
        break;
    case CONTROL_MOTION_ARC:
        arc_tick(motion);
        break;
    case CONTROL_MOTION_WAIT:
        control_drive_halt(drive);
        if ((int32_t)(now_ms - motion->until_ms) >= 0) {
            finish(motion);
        }
        break;
    default:
        break;
    }
}
