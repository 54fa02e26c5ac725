/*
 * Messages from the control unit to the PC (2015 system section 2.2): position,
 * mode, explored square, wall, goal, regulator settings, mission phase, implausible
 * readings; and the sound
 * command to the comm unit. Every frame is packed by the protocol library
 * and addressed with bus_address_for_header.
 */
#ifndef CONTROL_REPORTS_H
#define CONTROL_REPORTS_H

#include <stdint.h>

#include "core/control/control_compass.h"
#include "core/control/control_io.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    const control_io *io;
    void *context;
    uint16_t send_failures; /* frames the bus driver did not take */
} control_reporter;

void control_report_position(control_reporter *reporter, control_coordinate at);
void control_report_drivable(control_reporter *reporter, control_coordinate at);
void control_report_wall(control_reporter *reporter, control_coordinate at);
void control_report_goal(control_reporter *reporter, control_coordinate at);
void control_report_autonomous(control_reporter *reporter);
void control_report_manual(control_reporter *reporter);
/* 0x36: the gains as their wire bytes (units of 32) and the trim. */
void control_report_regulator(control_reporter *reporter, uint8_t kp_byte, uint8_t kd_byte,
                              int8_t trim);
/* 0x37: the mission phase (ronny_mission_phase) and the square the robot
 * is in. Returns 1 when the bus took it. */
int control_report_phase(control_reporter *reporter, uint8_t phase, control_coordinate at);
/* 0x38: the sensors (bit i: 0x40 order) whose readings were unusable. */
void control_report_implausible(control_reporter *reporter, uint8_t sensors);
/* 0xD1 to the comm unit's buzzer: a tune number or RONNY_SOUND_STOP. */
void control_report_sound(control_reporter *reporter, uint8_t sound);
/* One map square again for the End resend: 0x33 or 0x34 by its cell.
 * Returns 1 when the bus took it. */
int control_report_square(control_reporter *reporter, control_coordinate at, int wall);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_REPORTS_H */
