/*
 * What the comm unit passes from the bus to the PC and how often.
 *
 * - 0x40 sensor readings (25 Hz): the first and then every fifth is sent to
 *   the PC as 0xB0 with the same ten data bytes (5 Hz).
 * - 0x41 odometry (up to 1 kHz): distance and rotation are summed; at most
 *   every RELAY_ODOMETRY_PERIOD_MS the sums go to the PC as one 0x41, each
 *   saturated to a signed byte, the rest carried into the next relay.
 *
 * The period is short: the station dead-reckons the robot from these
 * messages (manual mode has nothing else), and a robot turning in place
 * turns some 700 degrees a second. Summed over 200 ms (as this unit once
 * did) a relay said 127 degrees where the robot had turned 140 and the map's
 * marker lagged the robot by a third of a turn. At 2 ms the sensor unit's
 * own messages (one per 5 encoder ticks of a wheel: about 6.5 degrees
 * turning in place, 3.5 mm driving) pass one by one at every speed the robot
 * drives and turns, and the link carries at most 1,500 bytes a second of them
 * (13 % of 115200 baud; about 900 at the robot's top speed).
 * docs/pose-estimation.md has the error budget.
 */
#ifndef RONNY_RELAY_H
#define RONNY_RELAY_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RELAY_SENSOR_EVERY 5u
#define RELAY_ODOMETRY_PERIOD_MS 2u

typedef struct {
    uint8_t sensor_count; /* 0x40 seen since the last relayed one, mod 5 */
} sensor_decimator;

void sensor_decimator_init(sensor_decimator *decimator);

/* One 0x40 arrived. Returns 1 when this one is to be relayed. */
int sensor_decimator_take(sensor_decimator *decimator);

typedef struct {
    int32_t distance_mm;  /* summed, not yet relayed */
    int32_t rotation_deg;
    uint8_t relayed_once;
    uint32_t last_relay_ms;
} odometry_summer;

void odometry_summer_init(odometry_summer *summer);

/* Adds one 0x41's values. */
void odometry_summer_add(odometry_summer *summer, int8_t distance_mm, int8_t rotation_deg);

/* 1 when something is summed and the last relay is at least
 * RELAY_ODOMETRY_PERIOD_MS before now_ms (or there was none yet). */
int odometry_summer_due(const odometry_summer *summer, uint32_t now_ms);

/* Takes the sums saturated to -128..127 (the rest stays) and records
 * now_ms as the relay time. */
void odometry_summer_take(odometry_summer *summer, uint32_t now_ms, int8_t *distance_mm,
                          int8_t *rotation_deg);

/* Gives back what a take returned, for a relay the UART could not take;
 * the relay time stays, so the next try waits a period. */
void odometry_summer_give_back(odometry_summer *summer, int8_t distance_mm, int8_t rotation_deg);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_RELAY_H */
