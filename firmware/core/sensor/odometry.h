/*
 * Encoder ticks to the 0x41 message: distance moved and rotation since the
 * last message, each a signed byte in whole mm and whole degrees.
 *
 * The scales are those of the 2015 sensor unit: every tick of one wheel
 * moves the robot's centre 90/256 mm (0.352 mm: an effective wheel of
 * 33.6 mm, 150 ticks per turn) and turns the robot 165/256 degree (0.645
 * degree: a wheel track of 62.5 mm with that wheel). Each tick is added at
 * once in 1/256 units; a message takes the whole units and carries the rest
 * into the next one, so nothing is lost over any number of messages.
 *
 * Sign of the rotation, as in 2015: positive is counter-clockwise seen from
 * above (the left turn), so a right-wheel tick forward adds and a left-wheel
 * tick forward subtracts.
 */
#ifndef RONNY_ODOMETRY_H
#define RONNY_ODOMETRY_H

#include <stdint.h>

#include "core/sensor/quadrature.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ODOMETRY_TICKS_PER_REVOLUTION 150
/* Centre travel per tick of one wheel, in 1/256 mm: the default of the
 * calibration's distance_per_tick (sensor_calibration.h). */
#define ODOMETRY_DISTANCE_PER_TICK_256 90
/* Rotation per tick of one wheel, in 1/256 degree: the default of the
 * calibration's rotation_per_tick (sensor_calibration.h), 1.0 degree per
 * rotation unit on the nominal 62.5 mm track. */
#define ODOMETRY_ROTATION_PER_TICK_256 165

/* A 0x41 message is due after this many ticks of either wheel (2015
 * system section 2.2). */
#define ODOMETRY_TICKS_PER_MESSAGE 5u

typedef struct {
    int16_t distance_per_tick_256; /* ODOMETRY_DISTANCE_PER_TICK_256 or calibrated */
    int16_t rotation_per_tick_256; /* ODOMETRY_ROTATION_PER_TICK_256 or calibrated */
    int32_t distance_256; /* not yet sent, in 1/256 mm */
    int32_t rotation_256; /* not yet sent, in 1/256 degree */
    uint8_t ticks_since_message[SENSOR_WHEEL_COUNT]; /* both directions */
} odometry;

/* Nothing carried, the default distance and rotation per tick. */
void odometry_init(odometry *odo);

/* One tick of a wheel in a direction (+1 forward, -1 backward; any other
 * value is taken by its sign, 0 is ignored). Returns 1 when a message is
 * due: ODOMETRY_TICKS_PER_MESSAGE ticks of either wheel since the last. */
int odometry_tick(odometry *odo, sensor_wheel wheel, int8_t direction);

/* 1 when a message is due (see odometry_tick). */
int odometry_message_due(const odometry *odo);

/* Takes the whole mm and degrees accumulated so far (rounded down, each
 * saturated to -128..127, the rest stays) and restarts the tick count. */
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
