/*
 * The stall watch of the autonomous mission: the wheels are driven but do
 * not turn. While either motor's PWM is at least CONTROL_STALL_MIN_PWM and
 * no odometry (0x41) with movement in it arrives for CONTROL_STALL_MS, the
 * robot is stuck: against a wall it drove into, or held by something. The
 * mission then stops (ABORTED) rather than push on until the time limit.
 * Which of the two it was, the IR sensors tell (control_stall_reason):
 * something within the front sensor's minimum range, or beside a side
 * sensor within its minimum range, is a collision; nothing that close is a
 * stall (a wheel or a motor blocked).
 *
 * Odometry comes every 5 encoder ticks (3.5 mm of a wheel), every few tens
 * of milliseconds even at the slowest PWM the mission drives with, so a
 * second without any is far beyond a moving robot. The creeping correction
 * of a turn (CONTROL_SPEED_ROTATE_CREEP) is below the PWM threshold, where a
 * real motor may not turn at all; the active brake's reverse pulse lasts
 * CONTROL_BRAKE_MS.
 */
#ifndef CONTROL_STALL_H
#define CONTROL_STALL_H

#include <stdint.h>

#include "core/control/control_drive.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_STALL_MIN_PWM 60u
#define CONTROL_STALL_MS 1000u

typedef enum {
    CONTROL_ABORT_MANUAL_SWITCH = 0,
    CONTROL_ABORT_COLLISION = 1,
    CONTROL_ABORT_STALL = 2
} control_abort_reason;

typedef struct {
    uint8_t driven;        /* a motor at CONTROL_STALL_MIN_PWM or more */
    uint32_t still_since_ms; /* driven, and no movement since then */
} control_stall_watch;

void control_stall_init(control_stall_watch *watch);

/* Odometry with a non-zero distance or rotation arrived. */
void control_stall_moved(control_stall_watch *watch, uint32_t now_ms);

/* One tick with the drive's outputs: 1 when the motors have been driven
 * for CONTROL_STALL_MS without any movement. */
int control_stall_tick(control_stall_watch *watch, const control_drive *drive, uint32_t now_ms);

/* Collision or stall, from the latest IR readings (0x40). */
control_abort_reason control_stall_reason(const uint16_t sensors_mm[RONNY_IR_COUNT]);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_STALL_H */
