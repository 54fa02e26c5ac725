/*
 * Messages from the control unit to the PC (digest section 2): position,
 * mode, explored square, wall, goal. Every frame is packed by the protocol
 * library and addressed with bus_address_for_header.
 */
#ifndef CONTROL_REPORTS_H
#define CONTROL_REPORTS_H

#include <stdint.h>

#include "control_compass.h"
#include "control_io.h"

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

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_REPORTS_H */
