#include "core/comm/relay.h"

#include <string.h>

void sensor_decimator_init(sensor_decimator *decimator)
{
    decimator->sensor_count = 0;
}

int sensor_decimator_take(sensor_decimator *decimator)
{
    int relay = decimator->sensor_count == 0;
    decimator->sensor_count = (uint8_t)((decimator->sensor_count + 1u) % RELAY_SENSOR_EVERY);
    return relay;
}

void odometry_summer_init(odometry_summer *summer)
{
    memset(summer, 0, sizeof *summer);
}

/* Keeps a sum far from int32 overflow even if the PC is never reached. */
static int32_t add_bounded(int32_t sum, int32_t value)
{
    const int32_t limit = 1000000000L;
    sum += value;
    if (sum > limit) {
        return limit;
    }
    return sum < -limit ? -limit : sum;
}

void odometry_summer_add(odometry_summer *summer, int8_t distance_mm, int8_t rotation_deg)
{
    summer->distance_mm = add_bounded(summer->distance_mm, distance_mm);
    summer->rotation_deg = add_bounded(summer->rotation_deg, rotation_deg);
}

int odometry_summer_due(const odometry_summer *summer, uint32_t now_ms)
{
    if (summer->distance_mm == 0 && summer->rotation_deg == 0) {
        return 0;
    }
    return !summer->relayed_once ||
           (uint32_t)(now_ms - summer->last_relay_ms) >= RELAY_ODOMETRY_PERIOD_MS;
}

static int8_t take_saturated(int32_t *sum)
{
    int32_t part = *sum > 127 ? 127 : (*sum < -128 ? -128 : *sum);
    *sum -= part;
    return (int8_t)part;
}

void odometry_summer_take(odometry_summer *summer, uint32_t now_ms, int8_t *distance_mm,
                          int8_t *rotation_deg)
{
    *distance_mm = take_saturated(&summer->distance_mm);
    *rotation_deg = take_saturated(&summer->rotation_deg);
    summer->relayed_once = 1;
    summer->last_relay_ms = now_ms;
}

void odometry_summer_give_back(odometry_summer *summer, int8_t distance_mm, int8_t rotation_deg)
{
    odometry_summer_add(summer, distance_mm, rotation_deg);
}
