#include "core/sensor/odometry.h"

#include <string.h>

/* Division rounding toward minus infinity (C rounds toward zero), so the
 * carried remainder is never negative and the rule is the same both ways. */
static int32_t floor_div_256(int32_t value)
{
    int32_t quotient = value / 256;
    if (value % 256 != 0 && value < 0) {
        quotient--;
    }
    return quotient;
}

/* Whole units out of an accumulator, saturated to a signed byte. */
static int8_t take_whole(int32_t *units_256)
{
    int32_t whole = floor_div_256(*units_256);
    if (whole > 127) {
        whole = 127;
    } else if (whole < -128) {
        whole = -128;
    }
    *units_256 -= whole * 256;
    return (int8_t)whole;
}

void odometry_init(odometry *odo)
{
    memset(odo, 0, sizeof *odo);
    odo->distance_per_tick_256 = ODOMETRY_DISTANCE_PER_TICK_256;
    odo->rotation_per_tick_256 = ODOMETRY_ROTATION_PER_TICK_256;
}

int odometry_tick(odometry *odo, sensor_wheel wheel, int8_t direction)
{
    int32_t step;
    if (direction == 0 || (unsigned)wheel >= SENSOR_WHEEL_COUNT) {
        return odometry_message_due(odo);
    }
    step = direction > 0 ? 1 : -1;
    odo->distance_256 += step * odo->distance_per_tick_256;
    /* The right wheel forward turns the robot left: counter-clockwise. */
    odo->rotation_256 +=
        (wheel == SENSOR_WHEEL_RIGHT ? step : -step) * odo->rotation_per_tick_256;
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
    *distance_mm = take_whole(&odo->distance_256);
    *rotation_deg = take_whole(&odo->rotation_256);
    odo->ticks_since_message[SENSOR_WHEEL_LEFT] = 0;
    odo->ticks_since_message[SENSOR_WHEEL_RIGHT] = 0;
}

void odometry_give_back(odometry *odo, int8_t distance_mm, int8_t rotation_deg)
{
    odo->distance_256 += (int32_t)distance_mm * 256;
    odo->rotation_256 += (int32_t)rotation_deg * 256;
}

int32_t odometry_pending_distance_256(const odometry *odo)
{
    return odo->distance_256;
}

int32_t odometry_pending_rotation_256(const odometry *odo)
{
    return odo->rotation_256;
}
