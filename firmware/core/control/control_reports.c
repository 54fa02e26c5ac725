/* Map and mode messages to the PC; see control_reports.h. */
#include "core/control/control_reports.h"

#include "core/bus/bus_address.h"
#include "protocol/ronny_protocol.h"

static int send(control_reporter *reporter, const uint8_t *frame, size_t length)
{
    if (length == 0u || !reporter->io || !reporter->io->bus_send ||
        !reporter->io->bus_send(reporter->context, bus_address_for_header(frame[0]), frame,
                                (uint8_t)length)) {
        ++reporter->send_failures;
        return 0;
    }
    return 1;
}

void control_report_position(control_reporter *reporter, control_coordinate at)
{
    uint8_t frame[RONNY_LEN_POSITION];
    send(reporter, frame, ronny_pack_position(frame, sizeof frame, at.x, at.y));
}

void control_report_drivable(control_reporter *reporter, control_coordinate at)
{
    uint8_t frame[RONNY_LEN_MAPPED_SQUARE];
    send(reporter, frame, ronny_pack_mapped_square(frame, sizeof frame, at.x, at.y));
}

void control_report_wall(control_reporter *reporter, control_coordinate at)
{
    uint8_t frame[RONNY_LEN_MAPPED_WALL];
    send(reporter, frame, ronny_pack_mapped_wall(frame, sizeof frame, at.x, at.y));
}

void control_report_goal(control_reporter *reporter, control_coordinate at)
{
    uint8_t frame[RONNY_LEN_MAPPED_GOAL];
    send(reporter, frame, ronny_pack_mapped_goal(frame, sizeof frame, at.x, at.y));
}

void control_report_autonomous(control_reporter *reporter)
{
    uint8_t frame[RONNY_LEN_AUTONOMOUS_MODE];
    send(reporter, frame, ronny_pack_autonomous_mode(frame, sizeof frame));
}

void control_report_manual(control_reporter *reporter)
{
    uint8_t frame[RONNY_LEN_MANUAL_MODE];
    send(reporter, frame, ronny_pack_manual_mode(frame, sizeof frame));
}

void control_report_regulator(control_reporter *reporter, uint8_t kp_byte, uint8_t kd_byte,
                              int8_t trim)
{
    uint8_t frame[RONNY_LEN_REGULATOR_SETTINGS];
    send(reporter, frame, ronny_pack_regulator_settings(frame, sizeof frame, kp_byte, kd_byte, trim));
}

int control_report_phase(control_reporter *reporter, uint8_t phase, control_coordinate at)
{
    uint8_t frame[RONNY_LEN_MISSION_PHASE];
    return send(reporter, frame, ronny_pack_mission_phase(frame, sizeof frame, phase, at.x, at.y));
}

void control_report_implausible(control_reporter *reporter, uint8_t sensors)
{
    uint8_t frame[RONNY_LEN_IMPLAUSIBLE_READINGS];
    send(reporter, frame, ronny_pack_implausible_readings(frame, sizeof frame, sensors));
}

void control_report_sound(control_reporter *reporter, uint8_t sound)
{
    uint8_t frame[RONNY_LEN_PLAY_SOUND];
    send(reporter, frame, ronny_pack_play_sound(frame, sizeof frame, sound));
}

int control_report_square(control_reporter *reporter, control_coordinate at, int wall)
{
    uint8_t frame[RONNY_MAX_FRAME];
    size_t length = wall ? ronny_pack_mapped_wall(frame, sizeof frame, at.x, at.y)
                         : ronny_pack_mapped_square(frame, sizeof frame, at.x, at.y);
    return send(reporter, frame, length);
}
