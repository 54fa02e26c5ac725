/*
 * Encoder ticks to the 0x41 message: distance moved and rotation since the
 * last message, each a signed byte in whole mm and whole degrees.
 *
 * Every tick is converted at once into 1/256 mm and 1/256 degree fixed
 * point (seed 5.2.3); a message takes the whole units and carries the
 * remainder into the next one, so nothing is lost over any number of
 * messages. The per-tick scale is not a whole number of 1/256 units, so the
 * part of it below 1/256 is carried as well (as an exact fraction); the sum
 * of all messages then stays within 1/256 mm of the true distance.
 *
 * Geometry: 150 ticks per wheel revolution, 32 mm wheels. The distance is
 * that of the robot's centre, (left + right) / 2. The rotation is
 * (left - right) / track in degrees: positive when the left wheel moved
 * further forward, i.e. the robot turned right (clockwise seen from above).
 */
#ifndef RONNY_ODOMETRY_H
#define RONNY_ODOMETRY_H

#include <stdint.h>

#include "quadrature.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ODOMETRY_TICKS_PER_REVOLUTION 150
#define ODOMETRY_WHEEL_DIAMETER_MM 32
/* Distance between the two wheels' contact points. The seed gives no
 * figure; 70 mm is the estimate for two 50:1 micro gear motors mounted back
 * to back (encoders in the middle) under the 127 mm base plate with 32 mm
 * wheels on their shafts. See docs/firmware.md. */
#define ODOMETRY_WHEEL_TRACK_MM 70

/* A 0x41 message is due after this many ticks of either wheel. */
#define ODOMETRY_TICKS_PER_MESSAGE 5u

/* pi as 355/113: relative error 8.5e-8, far below 1/256 mm per metre. */
#define ODOMETRY_PI_NUMERATOR 355
#define ODOMETRY_PI_DENOMINATOR 113

/* One tick of (left + right) moves the centre pi * D / (2 * 150) mm, in
 * 1/256 mm: DISTANCE_STEP_NUM / DISTANCE_STEP_DEN. */
#define ODOMETRY_DISTANCE_STEP_NUM \
    ((int32_t)ODOMETRY_PI_NUMERATOR * ODOMETRY_WHEEL_DIAMETER_MM * 256)
#define ODOMETRY_DISTANCE_STEP_DEN \
    ((int32_t)ODOMETRY_PI_DENOMINATOR * 2 * ODOMETRY_TICKS_PER_REVOLUTION)

/* One tick of (left - right) turns the robot pi * D / 150 / track radians
 * = 180 * D / (150 * track) degrees, in 1/256 degree:
 * ROTATION_STEP_NUM / ROTATION_STEP_DEN (pi cancels). */
#define ODOMETRY_ROTATION_STEP_NUM ((int32_t)180 * ODOMETRY_WHEEL_DIAMETER_MM * 256)
#define ODOMETRY_ROTATION_STEP_DEN \
    ((int32_t)ODOMETRY_TICKS_PER_REVOLUTION * ODOMETRY_WHEEL_TRACK_MM)

/* A quantity in 1/256 units plus the exact fraction below that. */
typedef struct {
    int32_t units_256;   /* not yet sent, in 1/256 mm or 1/256 degree */
    int32_t fraction;    /* 0 <= fraction < step denominator: below 1/256 */
} odometry_accumulator;

typedef struct {
    odometry_accumulator distance;
    odometry_accumulator rotation;
    uint8_t ticks_since_message[SENSOR_WHEEL_COUNT]; /* both directions */
} odometry;

void odometry_init(odometry *odo);

/* One tick of a wheel in a direction (+1 forward, -1 backward; any other
 * value is taken by its sign, 0 is ignored). Returns 1 when a message is
 * due: ODOMETRY_TICKS_PER_MESSAGE ticks of either wheel since the last. */
int odometry_tick(odometry *odo, sensor_wheel wheel, int8_t direction);

/* 1 when a message is due (see odometry_tick). */
int odometry_message_due(const odometry *odo);

/* Takes the whole mm and degrees accumulated so far (each saturated to
 * -128..127, the rest stays) and restarts the tick count. */
void odometry_take(odometry *odo, int8_t *distance_mm, int8_t *rotation_deg);

/* Gives back what a take returned, for a message that could not be sent. */
void odometry_give_back(odometry *odo, int8_t distance_mm, int8_t rotation_deg);

/* What is carried, in 1/256 mm and 1/256 degree (whole units included). */
int32_t odometry_pending_distance_256(const odometry *odo);
int32_t odometry_pending_rotation_256(const odometry *odo);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_ODOMETRY_H */
