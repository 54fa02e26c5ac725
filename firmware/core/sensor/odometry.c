#include "odometry.h"

#include <string.h>

/* Division rounding toward minus infinity (C rounds toward zero), so the
 * carried remainder is never negative and the rule is the same both ways. */
static int32_t floor_div(int32_t value, int32_t divisor)
{
    int32_t quotient = value / divisor;
    if ((value % divisor != 0) && ((value < 0) != (divisor < 0))) {
        quotient--;
    }
    return quotient;
}

/* Adds steps * numerator / denominator of a 1/256 unit, exactly. */
static void accumulate(odometry_accumulator *acc, int32_t steps, int32_t numerator,
                       int32_t denominator)
{
    int32_t whole;
    acc->fraction += steps * numerator;
    whole = floor_div(acc->fraction, denominator);
    acc->fraction -= whole * denominator;
    acc->units_256 += whole;
}

/* Whole units out of the accumulator, saturated to a signed byte. */
static int8_t take_whole(odometry_accumulator *acc)
{
    int32_t whole = floor_div(acc->units_256, 256);
    if (whole > 127) {
        whole = 127;
    } else if (whole < -128) {
        whole = -128;
    }
    acc->units_256 -= whole * 256;
    return (int8_t)whole;
}

void odometry_init(odometry *odo)
{
    memset(odo, 0, sizeof *odo);
}

int odometry_tick(odometry *odo, sensor_wheel wheel, int8_t direction)
{
    int32_t step;
    if (direction == 0 || (unsigned)wheel >= SENSOR_WHEEL_COUNT) {
        return odometry_message_due(odo);
    }
    step = direction > 0 ? 1 : -1;
    accumulate(&odo->distance, step, ODOMETRY_DISTANCE_STEP_NUM, ODOMETRY_DISTANCE_STEP_DEN);
    /* Left forward turns right (positive), right forward turns left. */
    accumulate(&odo->rotation, wheel == SENSOR_WHEEL_LEFT ? step : -step,
               ODOMETRY_ROTATION_STEP_NUM, ODOMETRY_ROTATION_STEP_DEN);
    if (odo->ticks_since_message[wheel] < UINT8_MAX) {
        odo->ticks_since_message[wheel]++;
    }
    return odometry_message_due(odo);
}

int odometry_message_due(const odometry *odo)
{
    return odo->ticks_since_message[SENSOR_WHEEL_LEFT] >= ODOMETRY_TICKS_PER_MESSAGE ||
           odo->ticks_since_message[SENSOR_WHEEL_RIGHT] >= ODOMETRY_TICKS_PER_MESSAGE;
}

void odometry_take(odometry *odo, int8_t *distance_mm, int8_t *rotation_deg)
{
    *distance_mm = take_whole(&odo->distance);
    *rotation_deg = take_whole(&odo->rotation);
    odo->ticks_since_message[SENSOR_WHEEL_LEFT] = 0;
    odo->ticks_since_message[SENSOR_WHEEL_RIGHT] = 0;
}

void odometry_give_back(odometry *odo, int8_t distance_mm, int8_t rotation_deg)
{
    odo->distance.units_256 += (int32_t)distance_mm * 256;
    odo->rotation.units_256 += (int32_t)rotation_deg * 256;
}

int32_t odometry_pending_distance_256(const odometry *odo)
{
    return odo->distance.units_256;
}

int32_t odometry_pending_rotation_256(const odometry *odo)
{
    return odo->rotation.units_256;
}
