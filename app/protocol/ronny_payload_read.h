/*
 * Internal to the protocol library: reading a payload shape's bytes into a
 * ronny_message, with its range checks. Inline, because both ronny_unpack and
 * the decoder's frame-at-a-time path (ronny_decoder.c) read every frame
 * through it and a call per frame is a large share of a frame's cost.
 */
#ifndef RONNY_PAYLOAD_READ_H
#define RONNY_PAYLOAD_READ_H

#include "protocol/ronny_protocol.h"

/* The two ASCII bytes that follow 'F' in the 2015 error report ("FEL"). */
#define RONNY_BUS_ERROR_MARK_1 0x45u /* 'E' */
#define RONNY_BUS_ERROR_MARK_2 0x4Cu /* 'L' */

static inline uint16_t ronny_read_u16(const uint8_t *in)
{
    return (uint16_t)(((unsigned)in[0] << 8) | in[1]);
}

/* Two's complement byte to int8_t without implementation-defined conversion. */
static inline int8_t ronny_to_signed(uint8_t byte)
{
    return byte < 128u ? (int8_t)byte : (int8_t)((int)byte - 256);
}

static inline int ronny_coordinate_valid(uint8_t value)
{
    return value <= RONNY_MAP_MAX_COORDINATE;
}

static inline int ronny_phase_valid(uint8_t value)
{
    return value < RONNY_MISSION_PHASE_COUNT;
}

static inline int ronny_calibration_status_valid(uint8_t value)
{
    return value < RONNY_CALIBRATION_STATUS_COUNT;
}

static inline int16_t ronny_read_s16(const uint8_t *in)
{
    uint16_t raw = ronny_read_u16(in);
    return raw < 0x8000u ? (int16_t)raw : (int16_t)((int32_t)raw - 65536);
}

/* The length of a frame of the payload shape, header included. */
#define RONNY_FRAME_LEN(shape) (1u + RONNY_PAYLOAD_LEN_##shape)

/* Reads the payload after the header into out->u; returns the frame's length
 * (header included), or 0 when the payload is out of range (a map coordinate
 * above RONNY_MAP_MAX_COORDINATE, an unknown mission phase or calibration
 * status, wrong marker bytes). out->id is the
 * caller's.
 *
 * Tests in the order of how often the robot sends each shape (sensor
 * values, odometry, map squares, bus health, then the rare ones), and no
 * switch: a switch becomes one indirect jump, which a mixed stream
 * mispredicts often enough to take half the decoder's time on the host;
 * conditional branches in this order are predicted well. Each test returns
 * its own constant length, so a caller that steps to the next frame by it
 * does not wait for the header's table row (the branch is predicted; the
 * row's load is not). (The compiler may turn such a chain back into a jump
 * table, so ronny_decoder.c is compiled without jump tables:
 * app/protocol/CMakeLists.txt.) */
static inline unsigned ronny_read_payload(uint8_t payload, const uint8_t *in, ronny_message *out)
{
    unsigned i;
    if (payload == RONNY_PAYLOAD_DISTANCES) {
        for (i = 0; i < RONNY_IR_COUNT; ++i)
            out->u.distances_mm[i] = ronny_read_u16(in + 2 * i);
        return RONNY_FRAME_LEN(DISTANCES);
    }
    if (payload == RONNY_PAYLOAD_ODOMETRY) {
        out->u.odometry.distance_mm = ronny_to_signed(in[0]);
        out->u.odometry.rotation_deg = ronny_to_signed(in[1]);
        return RONNY_FRAME_LEN(ODOMETRY);
    }
    if (payload == RONNY_PAYLOAD_COORDINATES) {
        out->u.coordinates.x = in[0];
        out->u.coordinates.y = in[1];
        return ronny_coordinate_valid(in[0]) && ronny_coordinate_valid(in[1])
                   ? RONNY_FRAME_LEN(COORDINATES)
                   : 0;
    }
    if (payload == RONNY_PAYLOAD_BUS_HEALTH) {
        out->u.bus_health.arbitration_lost = ronny_read_u16(in);
        out->u.bus_health.retries = ronny_read_u16(in + 2);
        out->u.bus_health.dropped_frames = ronny_read_u16(in + 4);
        out->u.bus_health.uart_overruns = ronny_read_u16(in + 6);
        return RONNY_FRAME_LEN(BUS_HEALTH);
    }
    if (payload == RONNY_PAYLOAD_NONE)
        return RONNY_FRAME_LEN(NONE);
    if (payload == RONNY_PAYLOAD_DISTANCE_ONLY) {
        out->u.odometry.distance_mm = ronny_to_signed(in[0]);
        out->u.odometry.rotation_deg = 0;
        return RONNY_FRAME_LEN(DISTANCE_ONLY);
    }
    if (payload == RONNY_PAYLOAD_BYTE) {
        out->u.value = in[0];
        return RONNY_FRAME_LEN(BYTE);
    }
    if (payload == RONNY_PAYLOAD_SIGNED_BYTE) {
        out->u.signed_value = ronny_to_signed(in[0]);
        return RONNY_FRAME_LEN(SIGNED_BYTE);
    }
    if (payload == RONNY_PAYLOAD_REGULATOR) {
        out->u.regulator.kp_byte = in[0];
        out->u.regulator.kd_byte = in[1];
        out->u.regulator.trim = ronny_to_signed(in[2]);
        return RONNY_FRAME_LEN(REGULATOR);
    }
    if (payload == RONNY_PAYLOAD_MISSION_PHASE) {
        out->u.mission_phase.phase = in[0];
        out->u.mission_phase.x = in[1];
        out->u.mission_phase.y = in[2];
        return ronny_phase_valid(in[0]) && ronny_coordinate_valid(in[1]) &&
                       ronny_coordinate_valid(in[2])
                   ? RONNY_FRAME_LEN(MISSION_PHASE)
                   : 0;
    }
    if (payload == RONNY_PAYLOAD_CALIBRATION_WRITE) {
        out->u.calibration_write.field = in[0];
        out->u.calibration_write.value = ronny_read_s16(in + 1);
        return RONNY_FRAME_LEN(CALIBRATION_WRITE);
    }
    if (payload == RONNY_PAYLOAD_CALIBRATION) {
        out->u.calibration.status = in[0];
        out->u.calibration.version = in[1];
        out->u.calibration.field = in[2];
        out->u.calibration.value = ronny_read_s16(in + 3);
        return ronny_calibration_status_valid(in[0]) ? RONNY_FRAME_LEN(CALIBRATION) : 0;
    }
    if (payload == RONNY_PAYLOAD_BUS_ERROR) {
        out->u.bus_header = in[2];
        return in[0] == RONNY_BUS_ERROR_MARK_1 && in[1] == RONNY_BUS_ERROR_MARK_2
                   ? RONNY_FRAME_LEN(BUS_ERROR)
                   : 0;
    }
    return 0; /* not a payload shape */
}

#endif /* RONNY_PAYLOAD_READ_H */
