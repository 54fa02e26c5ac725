/*
 * Motion primitives of the autonomous mission, each finished by odometry
 * (0x41) and the front sensor, never by waiting:
 *
 *   square    drive forward one 400 mm square with the wall regulator; the
 *             square ends at 400 mm, or early once the front wall is
 *             closer than 230 mm (seed: the robot is then at the centre,
 *             the front sensor sitting 30 mm behind the axle; the seed
 *             allows that after 100 mm, here after half the square, see
 *             `advanced` below). The wall that closes the square is in
 *             the front sensor's view from the square's start (630 mm);
 *             once seen it also lets the square run up to 150 mm long, so
 *             the wall and not the odometry places the robot at the
 *             centre, and the speed tapers toward it. With
 *             stop_at_end the speed tapers so the robot halts at the centre;
 *             without it the robot rolls on at cruise speed into the next
 *             square (the mission chains squares in the same tick).
 *   rotate    turn in place to an odometry heading (the sum of all 0x41
 *             rotations), given as the held heading plus quarter turns.
 *   straight  forward or backward a distance, tapering to a halt.
 *   wait      stand still for a time (claw moves).
 *
 * The front reading is 20-60 ms old when it is used (the sensor unit
 * reports the mean of its last two 25 Hz samples), which at cruise speed
 * is 15-40 mm. control_motion_front_now therefore moves it forward by the
 * odometry since: the distance driven since the message plus half the
 * distance driven between the last two messages.
 *
 * Steering (control_motion_steering): while driving forward with a usable
 * wall the PD regulator's u steers, exactly as the seed says. Where the
 * regulator has no wall (its u is 0: junctions, open areas, reversing) the
 * robot would run open loop and the motors' mismatch would bend its path;
 * there an odometry heading hold steers instead, toward the held heading
 * (heading_deg: the last rotation's target, then learned beside walls):
 * u = CONTROL_HEADING_HOLD_PWM_PER_DEG x (rotation - heading_deg), with the
 * same v/2 limit. This hold is an addition to the seed.
 *
 * `done` is set once when a primitive finishes; the mission clears it when
 * it starts the next one. A square that meets a wall closer than 230 mm
 * before it is half driven did not reach a new centre (`advanced` 0): the
 * robot is still at the centre it started from (the odometry had ended the
 * last square early), now with the wall right ahead; it stops there.
 */
#ifndef CONTROL_MOTION_H
#define CONTROL_MOTION_H

#include <stdint.h>

#include "control_drive.h"
#include "control_regulator.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_SQUARE_MM 400
#define CONTROL_FRONT_SETBACK_MM 30       /* front sensor behind the axle */
/* Front reading at a square's centre with a wall ahead: the seed's 230 mm. */
#define CONTROL_SQUARE_FRONT_END_MM (CONTROL_SQUARE_MM / 2 + CONTROL_FRONT_SETBACK_MM)
#define CONTROL_SQUARE_FRONT_GRACE_MM 150 /* a seen front wall may end it this late */
/* The front sensor (GP2Y0A02YK) sees up to 891 mm: at a square's centre
 * the wall that closes the next square (630 mm) is in view, and one square
 * farther (1030 mm) is not. A wall ahead belongs to the square being driven
 * when it reads less than half a square beyond where the odometry expects
 * that square's centre; the wall one square farther is then always more
 * than half a square beyond it. */
#define CONTROL_FRONT_SAME_SQUARE_MM (CONTROL_SQUARE_MM / 2)

#define CONTROL_SPEED_CRUISE 230u         /* PWM when exploring square by square */
#define CONTROL_SPEED_KNOWN 255u          /* PWM on known squares (navigate) */
#define CONTROL_SPEED_CREEP 40u           /* PWM when arriving */
#define CONTROL_SPEED_ROTATE 80u
#define CONTROL_SPEED_ROTATE_CREEP 16u
#define CONTROL_SPEED_STRAIGHT 110u
#define CONTROL_TAPER_PWM_PER_MM 1        /* deceleration profile slope */
#define CONTROL_TAPER_PWM_PER_DEG 1
#define CONTROL_ROTATE_TOLERANCE_DEG 3
/* Degrees the robot still turns after the PWM is cut, per 100 PWM of
 * turning speed: 1.1 m/s wheel speed at PWM 255 (625 rpm on the 33.6 mm
 * wheel of the odometry scales) on the 62.5 mm track is 7.9 deg/s per PWM,
 * over the motors' 40 ms lag. The turn is cut that much early. */
#define CONTROL_ROTATE_COAST_DEG_PER_100_PWM 32
#define CONTROL_HEADING_HOLD_PWM_PER_DEG 2

typedef enum {
    CONTROL_MOTION_IDLE = 0,
    CONTROL_MOTION_SQUARE = 1,
    CONTROL_MOTION_ROTATE = 2,
    CONTROL_MOTION_STRAIGHT = 3,
    CONTROL_MOTION_WAIT = 4
} control_motion_kind;

typedef struct {
    int32_t odometry_mm;     /* sum of all 0x41 distances */
    int32_t rotation_deg;    /* minus the sum of all 0x41 rotations: clockwise positive */
    uint16_t front_mm;       /* latest front reading (0x40 sensor 5) */
    int32_t front_at_mm;     /* odometry when it arrived */
    int32_t front_step_mm;   /* odometry between the last two readings */
    int32_t heading_deg;     /* odometry heading of the current compass direction */
    int32_t heading_16;      /* the same in 1/16 degree, for the slow learning */
    uint8_t kind;            /* control_motion_kind */
    uint8_t done;
    uint8_t advanced;        /* square: 1 when it reached the next centre */
    uint8_t stop_at_end;     /* square: halt at the centre */
    uint8_t cruise;          /* square: PWM between the centres */
    uint8_t phase;           /* rotate: 0 = halting, 1 = turning, 2 = settling */
    int32_t start_mm;        /* odometry at the start of the primitive */
    int32_t target;          /* straight: signed mm; rotate: absolute degrees */
    uint32_t until_ms;       /* wait */
} control_motion;

void control_motion_init(control_motion *motion);

/* Inputs. rotation_deg as 0x41 carries it: counter-clockwise positive. */
void control_motion_odometry(control_motion *motion, int8_t distance_mm, int8_t rotation_deg);
void control_motion_front(control_motion *motion, uint16_t front_mm);

/* The front distance now: the latest reading moved on by the odometry
 * since; RONNY_IR_ABOVE_RANGE stays, a distance that would go to 0 or
 * below is RONNY_IR_BELOW_RANGE. */
uint16_t control_motion_front_now(const control_motion *motion);

/* One sensor message while driving: with both walls usable the regulator
 * keeps the robot parallel to them, so heading_deg follows the odometry
 * heading slowly (1/8 per message); odometry errors of earlier turns do
 * not stay in the heading the robot holds and turns from. */
void control_motion_learn_heading(control_motion *motion, const control_regulator *regulator,
                                  const control_drive *drive);

/* u for this tick: the regulator's, or the heading hold (see above). */
int16_t control_motion_steering(const control_motion *motion, const control_regulator *regulator,
                                const control_drive *drive);

/* Starting a primitive clears `done`. */
void control_motion_square(control_motion *motion, control_drive *drive, int stop_at_end,
                          uint8_t cruise_pwm);
void control_motion_rotate_to(control_motion *motion, control_drive *drive,
                              int32_t heading_deg);
void control_motion_straight(control_motion *motion, control_drive *drive, int32_t distance_mm);
void control_motion_wait(control_motion *motion, control_drive *drive, uint32_t now_ms,
                         uint32_t duration_ms);

/* Ask the running square to halt at its centre (e.g. the goal tape). */
void control_motion_request_stop(control_motion *motion);

/* Millimetres driven since the primitive began (signed). */
int32_t control_motion_travelled(const control_motion *motion);

/* One 500 Hz tick: sets the drive's desired speed, detects the end. */
void control_motion_tick(control_motion *motion, control_drive *drive, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MOTION_H */
