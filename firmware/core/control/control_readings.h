/*
 * Which of the sensor unit's readings (0x40) the control unit believes.
 *
 * A reading is unusable when it cannot be a distance the sensor measured:
 *
 *   above range  more than the sensor's farthest distance
 *                (RONNY_IR_SIDE_FARTHEST_MM, RONNY_IR_FRONT_FARTHEST_MM)
 *                yet not the above-range marker: the 2015 sensor unit
 *                summed two out-of-range markers in 16 bits, so "far" and
 *                "far" read 32767;
 *   halved       at most half the sensor's reading of the message before
 *                (plus CONTROL_READINGS_HALVING_SLACK_MM, the sensors'
 *                noise), that one and the one before it distances in range
 *                (a side sensor's while the robot is not turning): the same wrapped sum makes "far"
 *                and d read (d - 1) / 2, "too close" and d read d / 2. No
 *                wall comes half as close within 40 ms: at the robot's
 *                1.1 m/s a distance changes by about 45 mm per message.
 *                (A turn sweeps the side sensors across corners, and the
 *                project's sensor unit, averaging ADC values, reports one
 *                reading between "far" and a wall that comes into view, at
 *                more than twice the wall's distance: neither is judged.);
 *   after a wrap  at most half the sensor's range right after an above-range
 *                reading that was not the marker: that one was a wrapped
 *                "far + far", and "far + d" follows as (d - 1) / 2.
 *
 * An unusable reading is taken as "nothing seen within range"
 * (RONNY_IR_ABOVE_RANGE): the regulator drops that side, the mapping sees
 * no wall there, the square ends by odometry rather than at a false wall,
 * so the mission goes on degraded instead of driving by a wall that is not
 * there. (The project's sensor unit averages ADC values and never sends
 * either; a 2015 one does, and an image or a bus fault may.) The next
 * reading is judged against this one as it came, so a distance that is
 * really there is believed one message (40 ms) later.
 *
 * Every unusable reading is remembered by sensor; the control unit reports
 * them to the PC (0x38 implausible_readings, a bit per sensor in 0x40
 * order) at most once per CONTROL_READINGS_REPORT_MS, so the station says
 * why a mission degrades.
 */
#ifndef CONTROL_READINGS_H
#define CONTROL_READINGS_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_READINGS_HALVING_SLACK_MM 10u
#define CONTROL_READINGS_REPORT_MS 1000u

typedef struct {
    uint16_t previous_mm[RONNY_IR_COUNT]; /* each sensor's last reading, as it came */
    uint8_t has_previous;
    uint8_t settled;      /* bit i: sensor i's last two readings were both in range */
    uint8_t unreported;   /* sensors (bit i: 0x40 order) unusable since the last report */
    uint8_t reported_once;
    uint32_t reported_ms; /* when the last report went */
    uint16_t unusable[RONNY_IR_COUNT]; /* unusable readings per sensor since init */
} control_readings;

void control_readings_init(control_readings *readings);

/* One 0x40: writes what the unit may use to usable_mm (unusable readings
 * as RONNY_IR_ABOVE_RANGE) and remembers the unusable ones. turning: the
 * robot turns (in place or on an arc). */
void control_readings_check(control_readings *readings, const uint16_t raw_mm[RONNY_IR_COUNT],
                            uint8_t turning, uint16_t usable_mm[RONNY_IR_COUNT]);

/* The sensors to report now (0 when none, or when the last report is less
 * than CONTROL_READINGS_REPORT_MS old); call control_readings_reported
 * once they are sent. */
uint8_t control_readings_due(const control_readings *readings, uint32_t now_ms);
void control_readings_reported(control_readings *readings, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_READINGS_H */
