/*
 * Motion primitives of the autonomous mission, each finished by odometry
 * (0x41) and the front sensor, never by waiting:
 *
 *   square    drive forward one 400 mm square with the wall regulator; the
 *             square ends at 400 mm, or early once the front wall is
 *             closer than 230 mm (2015 system section 4.2: the robot is
 *             then at the centre, the front sensor sitting 30 mm behind
 *             the axle; 2015 allowed that after 100 mm, here after half
 *             the square, see
 *             `advanced` below). The wall that closes the square is in
 *             the front sensor's view from the square's start (630 mm);
 *             once seen it also lets the square run up to 150 mm long, so
 *             the wall and not the odometry places the robot at the
 *             centre. With that wall or stop_at_end the robot keeps its
 *             cruise speed until the active brake stops it at the centre
 *             (the motors' limit); otherwise it rolls on into the next
 *             square (the mission chains squares in the same tick).
 *   rotate    turn in place to an odometry heading (the sum of all 0x41
 *             rotations), given as the held heading plus quarter turns;
 *             braked where the wheels' modelled speed stops it on the
 *             heading, then corrected if still more than 3 deg off.
 *   arc       a quarter turn on the move through a known corner square:
 *             the previous square hands over CONTROL_ARC_RADIUS_MM before
 *             the corner's centre (no stop), the robot follows a circle of
 *             that radius round the corner's inner edge (the corridor's
 *             middle line) at CONTROL_SPEED_ARC, steered by the odometry
 *             heading along the arc, and hands over to the next square
 *             CONTROL_ARC_RADIUS_MM past the centre (control_motion_square
 *             counts those millimetres as driven).
 *   straight  forward or backward a distance, braked at its end.
 *   wait      stand still for a time (claw moves).
 *
 * The front reading is 20-60 ms old when it is used (the sensor unit
 * reports the mean of its last two 25 Hz samples), which at cruise speed
 * is 15-40 mm. control_motion_front_now therefore moves it forward by the
 * odometry since: the distance driven since the message plus half the
 * distance driven between the last two messages.
 *
 * Steering (control_motion_steering): while driving forward with a usable
 * wall the PD regulator's u steers, exactly as 2015 system section 3 says.
 * Where the
 * regulator has no wall (its u is 0: junctions, open areas, reversing) the
 * robot would run open loop and the motors' mismatch would bend its path;
 * there an odometry heading hold steers instead, toward the held heading
 * (heading_deg: the last rotation's target, then learned beside walls):
 * u = CONTROL_HEADING_HOLD_PWM_PER_DEG x (rotation - heading_deg), with the
 * same v/2 limit. This hold is an addition to the 2015 design.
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

#include "core/calibration/calibration_block.h"
#include "core/control/control_drive.h"
#include "core/control/control_regulator.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_SQUARE_MM 400
#define CONTROL_FRONT_SETBACK_MM 30       /* front sensor behind the axle */
/* Front reading at a square's centre with a wall ahead: 2015's 230 mm. */
#define CONTROL_SQUARE_FRONT_END_MM (CONTROL_SQUARE_MM / 2 + CONTROL_FRONT_SETBACK_MM)
#define CONTROL_SQUARE_FRONT_GRACE_MM 150 /* a seen front wall may end it this late */
/* The front sensor (GP2Y0A02YK) sees up to 891 mm: at a square's centre
 * the wall that closes the next square (630 mm) is in view, and one square
 * farther (1030 mm) is not. A wall ahead belongs to the square being driven
 * when it reads less than half a square beyond where the odometry expects
 * that square's centre; the wall one square farther is then always more
 * than half a square beyond it. */
#define CONTROL_FRONT_SAME_SQUARE_MM (CONTROL_SQUARE_MM / 2)

/* Speeds near the motors' limit: full PWM on known squares and for the
 * straight moves of the grab, the drop and the end. Exploring runs a little
 * below it: in the first squares, before the balance learning has the
 * motors' mismatch, a large mismatch bends the path into a wall more often
 * at full speed. A stop is made with the active brake (control_drive.h)
 * where it brings the robot to rest at the target, not by tapering to a
 * creep. */
#define CONTROL_SPEED_CRUISE 230u         /* PWM when exploring square by square */
#define CONTROL_SPEED_KNOWN 255u          /* PWM on known squares (navigate) */
#define CONTROL_SPEED_STRAIGHT 255u       /* PWM of the grab's, the drop's and the end's moves */
/* Into the maze at power-on speed: the balance learning (control_balance.h)
 * has not yet learned the motors' mismatch, and at full speed a few percent
 * of it bends the path into the entrance's walls before the heading hold
 * can straighten it. */
#define CONTROL_SPEED_ENTER 110u
#define CONTROL_SPEED_ROTATE 180u
#define CONTROL_SPEED_ROTATE_CREEP 16u
#define CONTROL_TAPER_PWM_PER_DEG 3       /* a small correction turns slower */
#define CONTROL_ROTATE_TOLERANCE_DEG 3
/* The active brake's reverse pulse stops a first-order motor at speed s in
 * 28 ms over s * 12.4 ms. The wheel speed is 1.1 m/s at PWM 255 (625 rpm
 * on the 33.6 mm wheel of the odometry scales), 4.31 mm/s per PWM: 5.35 mm
 * per 100 PWM, taken as 6, plus the odometry's step (a 0x41 every 5 ticks,
 * 3.5 mm) as a lead. Turning in place on the 62.5 mm track that speed is
 * 7.9 deg/s per PWM: 0.098 deg per PWM. */
/* The brake and coast leads below are the defaults of the calibration
 * (control_calibration.h): a robot's own are stored in its EEPROM. */
#define CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM 6
#define CONTROL_BRAKE_LEAD_MM 4
#define CONTROL_ROTATE_BRAKE_DEG_PER_100_PWM 10
#define CONTROL_HEADING_HOLD_PWM_PER_DEG 2

/* Arcs through corners. The radius puts the path on the corridor's middle
 * line (half a square from the inner corner). The speed is the outer
 * wheel's PWM: the centre then runs at 0.86 of it, 0.82 m/s at 220, and
 * the lateral acceleration v^2 / r is 3.4 m/s^2, about a third of g: about
 * half the grip of rubber wheels on a board floor, so the path does not
 * slide outward. The
 * inner wheel runs slower by the share track / (radius + track / 2),
 * 62.5 / 231 (the track of the odometry scales): in 1/256, the steering
 * that arc needs per PWM. The heading follows 180 / (pi r) deg per mm of
 * the arc: 0.2865 deg/mm at 200 mm, in 1/1024. The wheels' lag (40 ms)
 * holds the turn back at the start and carries it on at the end, each
 * about a lag's distance at arc speed: the previous square hands over that
 * much earlier and the arc ends that much short of its quarter circle. */
#define CONTROL_ARC_RADIUS_MM 200
#define CONTROL_SPEED_ARC 220u
#define CONTROL_ARC_STEER_256 69
#define CONTROL_ARC_DEG_PER_MM_1024 293
#define CONTROL_ARC_LENGTH_MM 314        /* pi r / 2 */
#define CONTROL_ARC_LAG_MM 30            /* about 40 ms at 0.82 m/s (calibrated) */
#define CONTROL_ARC_SLOW_MM 60           /* down to arc speed this far before */
/* The corner's far wall may hand over to the arc at most this much
 * earlier than the odometry would (it corrects the odometry's error). */
#define CONTROL_ARC_WALL_SLACK_MM 100

/* 0x41 rotation units per true degree, in 1/256, unless calibrated: the
 * simulated world's and the 2015 sensor unit's scale make one unit one
 * degree. The motion layer turns 0x41's units into degrees as they come
 * (rotation_deg below), so every heading and tolerance here is in true
 * degrees. */
#define CONTROL_ROTATION_UNITS_PER_DEGREE_256 256

typedef enum {
    CONTROL_MOTION_IDLE = 0,
    CONTROL_MOTION_SQUARE = 1,
    CONTROL_MOTION_ROTATE = 2,
    CONTROL_MOTION_STRAIGHT = 3,
    CONTROL_MOTION_WAIT = 4,
    CONTROL_MOTION_ARC = 5
} control_motion_kind;

typedef struct {
    const calibration_block *calibration; /* the unit's (control_calibration.h); NULL: defaults */
    int32_t odometry_mm;     /* sum of all 0x41 distances */
    int32_t rotation_units;  /* minus the sum of all 0x41 rotations: clockwise positive */
    int32_t rotation_deg;    /* the same in true degrees (rounded down) */
    uint16_t front_mm;       /* latest front reading (0x40 sensor 5) */
    int32_t front_at_mm;     /* odometry when it arrived */
    int32_t front_step_mm;   /* odometry between the last two readings */
    int32_t heading_deg;     /* odometry heading of the current compass direction */
    int32_t heading_16;      /* the same in 1/16 degree, for the slow learning */
    uint8_t kind;            /* control_motion_kind */
    uint8_t done;
    uint8_t advanced;        /* square: 1 when it reached the next centre */
    uint8_t stop_at_end;     /* square: halt at the centre */
    uint8_t arc_after;       /* square: hand over to an arc before the centre */
    uint8_t arc_carry;       /* the next square starts where an arc left it */
    int8_t arc_sign;         /* arc: +1 clockwise (right), -1 counter-clockwise */
    uint8_t cruise;          /* square: PWM between the centres; straight: its PWM */
    uint8_t phase;           /* rotate: 0 = halting, 1 = turning, 2 = settling */
    int32_t start_mm;        /* odometry at the start of the primitive */
    int32_t target;          /* straight: signed mm; rotate: absolute degrees */
    uint32_t until_ms;       /* wait */
} control_motion;

/* calibration: the unit's block, read on every use (a write takes effect
 * at once); NULL runs on the defaults. */
void control_motion_init(control_motion *motion, const calibration_block *calibration);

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
/* A square that hands over to an arc (see above) instead of reaching its
 * centre; the mission counts it as reached when it finishes. */
void control_motion_square_into_arc(control_motion *motion, control_drive *drive,
                                    uint8_t cruise_pwm);
/* The arc itself, a quarter turn to the held heading + 90 (clockwise 1)
 * or - 90 (clockwise 0). */
void control_motion_arc(control_motion *motion, control_drive *drive, int clockwise);
void control_motion_straight(control_motion *motion, control_drive *drive, int32_t distance_mm,
                             uint8_t pwm);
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
