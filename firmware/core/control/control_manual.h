/*
 * Manual mode: the PC's drive commands (0xC1..0xC6) move the motors
 * directly. The PC repeats a command at 20 Hz while a key is held; when no
 * drive command has arrived for CONTROL_MANUAL_DEADMAN_MS the motors stop
 * at once (not through the ramp) with the drive's active brake (a reverse
 * pulse of CONTROL_BRAKE_MS, then PWM 0; see control_drive.h), so a lost
 * link or a released key can never leave the robot driving or coasting.
 * The PC's stop (0xCB) applies the same brake at once.
 */
#ifndef CONTROL_MANUAL_H
#define CONTROL_MANUAL_H

#include <stdint.h>

#include "core/control/control_drive.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_MANUAL_DEADMAN_MS 150u
#define CONTROL_MANUAL_SPEED 140u
#define CONTROL_MANUAL_ROTATE_SPEED 90u

typedef struct {
    uint8_t driving;          /* a command is in force */
    uint32_t last_command_ms; /* arrival of the last drive command */
} control_manual;

void control_manual_init(control_manual *manual);

/* A drive command header (RONNY_HDR_DRIVE_FORWARD ... _FORWARD_LEFT) or the
 * stop (RONNY_HDR_STOP: brakes now when driving). Returns 0 for any other
 * header. */
int control_manual_command(control_manual *manual, control_drive *drive, uint8_t header,
                           uint32_t now_ms);

/* 500 Hz: the dead-man. Brakes once now_ms - last_command_ms >= 150. */
void control_manual_tick(control_manual *manual, control_drive *drive, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MANUAL_H */
