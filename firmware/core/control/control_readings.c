/* Plausibility of the IR readings; see control_readings.h. */
#include "core/control/control_readings.h"

void control_readings_init(control_readings *readings)
{
    for (uint8_t i = 0; i < RONNY_IR_COUNT; ++i) {
        readings->previous_mm[i] = RONNY_IR_ABOVE_RANGE;
        readings->unusable[i] = 0;
    }
    readings->settled = 0;
    readings->has_previous = 0;
    readings->unreported = 0;
    readings->reported_once = 0;
    readings->reported_ms = 0;
}

static uint16_t farthest_mm(uint8_t sensor)
{
    return sensor == RONNY_IR_FRONT ? RONNY_IR_FRONT_FARTHEST_MM : RONNY_IR_SIDE_FARTHEST_MM;
}

/* A distance the sensor can have measured (not a marker). */
static int in_range(uint8_t sensor, uint16_t mm)
{
    return mm != RONNY_IR_BELOW_RANGE && mm <= farthest_mm(sensor);
}

/* A distance in range, judged against the readings before it. */
static int plausible(const control_readings *readings, uint8_t sensor, uint16_t mm, uint8_t turning)
{
    if (!readings->has_previous) {
        return 1;
    }
    uint16_t before = readings->previous_mm[sensor];
    /* A turn sweeps the side sensors across corners; the front sensor
     * looks where the robot turns to. */
    int swept = turning && sensor != RONNY_IR_FRONT;
    if (!swept && (readings->settled & (1u << sensor)) && in_range(sensor, before)) {
        /* halved: at most half of it and the slack, in 32 bits */
        return (uint32_t)mm * 2u > (uint32_t)before + 2u * CONTROL_READINGS_HALVING_SLACK_MM;
    }
    if (before != RONNY_IR_ABOVE_RANGE && before > farthest_mm(sensor)) {
        /* After a wrapped "far + far" the sensor was far: what comes next
         * from "far + d" is (d - 1) / 2, at most half the range. */
        return mm > farthest_mm(sensor) / 2u;
    }
    return 1;
}

static int usable(const control_readings *readings, uint8_t sensor, uint16_t mm, uint8_t turning)
{
    if (mm == RONNY_IR_ABOVE_RANGE || mm == RONNY_IR_BELOW_RANGE) {
        return 1;
    }
    if (mm > farthest_mm(sensor)) {
        return 0; /* above range, and not the marker */
    }
    return plausible(readings, sensor, mm, turning);
}

void control_readings_check(control_readings *readings, const uint16_t raw_mm[RONNY_IR_COUNT],
                            uint8_t turning, uint16_t usable_mm[RONNY_IR_COUNT])
{
    for (uint8_t i = 0; i < RONNY_IR_COUNT; ++i) {
        /* Settled: this reading and the one before are both in range. */
        uint8_t settled = readings->has_previous && in_range(i, readings->previous_mm[i]) &&
                          in_range(i, raw_mm[i]);
        if (usable(readings, i, raw_mm[i], turning)) {
            usable_mm[i] = raw_mm[i];
        } else {
            usable_mm[i] = RONNY_IR_ABOVE_RANGE;
            readings->unreported |= (uint8_t)(1u << i);
            if (readings->unusable[i] < UINT16_MAX) {
                ++readings->unusable[i];
            }
        }
        readings->previous_mm[i] = raw_mm[i];
        readings->settled = (uint8_t)(settled ? readings->settled | (1u << i)
                                              : readings->settled & ~(1u << i));
    }
    readings->has_previous = 1;
}

uint8_t control_readings_due(const control_readings *readings, uint32_t now_ms)
{
    if (readings->reported_once && now_ms - readings->reported_ms < CONTROL_READINGS_REPORT_MS) {
        return 0;
    }
    return readings->unreported;
}

void control_readings_reported(control_readings *readings, uint32_t now_ms)
{
    readings->unreported = 0;
    readings->reported_once = 1;
    readings->reported_ms = now_ms;
}
