/* Payload shapes to bytes and back. Byte order is big-endian (high byte
 * first), as the 2015 firmware sent it. */
#include "protocol/ronny_payload_read.h"
#include "protocol/ronny_protocol.h"

int ronny_message_valid(const ronny_message *message)
{
    const ronny_message_info *info = ronny_info((ronny_msg_id)message->id);
    if (!info)
        return 0;
    if (info->payload == RONNY_PAYLOAD_COORDINATES)
        return ronny_coordinate_valid(message->u.coordinates.x) &&
               ronny_coordinate_valid(message->u.coordinates.y);
    if (info->payload == RONNY_PAYLOAD_MISSION_PHASE)
        return ronny_phase_valid(message->u.mission_phase.phase) &&
               ronny_coordinate_valid(message->u.mission_phase.x) &&
               ronny_coordinate_valid(message->u.mission_phase.y);
    if (info->payload == RONNY_PAYLOAD_CALIBRATION)
        return ronny_calibration_status_valid(message->u.calibration.status);
    return 1;
}

static void put_u16(uint16_t value, uint8_t *out)
{
    out[0] = (uint8_t)(value >> 8);
    out[1] = (uint8_t)(value & 0xFFu);
}

static void put_payload(const ronny_message *message, uint8_t payload, uint8_t *out)
{
    unsigned i;
    switch (payload) {
    case RONNY_PAYLOAD_COORDINATES:
        out[0] = message->u.coordinates.x;
        out[1] = message->u.coordinates.y;
        break;
    case RONNY_PAYLOAD_DISTANCES:
        for (i = 0; i < RONNY_IR_COUNT; ++i)
            put_u16(message->u.distances_mm[i], out + 2 * i);
        break;
    case RONNY_PAYLOAD_ODOMETRY:
        out[0] = (uint8_t)message->u.odometry.distance_mm;
        out[1] = (uint8_t)message->u.odometry.rotation_deg;
        break;
    case RONNY_PAYLOAD_DISTANCE_ONLY:
        out[0] = (uint8_t)message->u.odometry.distance_mm;
        break;
    case RONNY_PAYLOAD_BYTE:
        out[0] = message->u.value;
        break;
    case RONNY_PAYLOAD_SIGNED_BYTE:
        out[0] = (uint8_t)message->u.signed_value;
        break;
    case RONNY_PAYLOAD_BUS_ERROR:
        out[0] = RONNY_BUS_ERROR_MARK_1;
        out[1] = RONNY_BUS_ERROR_MARK_2;
        out[2] = message->u.bus_header;
        break;
    case RONNY_PAYLOAD_REGULATOR:
        out[0] = message->u.regulator.kp_byte;
        out[1] = message->u.regulator.kd_byte;
        out[2] = (uint8_t)message->u.regulator.trim;
        break;
    case RONNY_PAYLOAD_BUS_HEALTH:
        put_u16(message->u.bus_health.arbitration_lost, out);
        put_u16(message->u.bus_health.retries, out + 2);
        put_u16(message->u.bus_health.dropped_frames, out + 4);
        put_u16(message->u.bus_health.uart_overruns, out + 6);
        break;
    case RONNY_PAYLOAD_MISSION_PHASE:
        out[0] = message->u.mission_phase.phase;
        out[1] = message->u.mission_phase.x;
        out[2] = message->u.mission_phase.y;
        break;
    case RONNY_PAYLOAD_CALIBRATION_WRITE:
        out[0] = message->u.calibration_write.field;
        put_u16((uint16_t)message->u.calibration_write.value, out + 1);
        break;
    case RONNY_PAYLOAD_CALIBRATION:
        out[0] = message->u.calibration.status;
        out[1] = message->u.calibration.version;
        out[2] = message->u.calibration.field;
        put_u16((uint16_t)message->u.calibration.value, out + 3);
        break;
    default: /* RONNY_PAYLOAD_NONE */
        break;
    }
}

size_t ronny_pack(const ronny_message *message, uint8_t *buf, size_t cap)
{
    const ronny_message_info *info = ronny_info((ronny_msg_id)message->id);
    if (!info || cap < info->length || !ronny_message_valid(message))
        return 0;
    buf[0] = info->header;
    put_payload(message, info->payload, buf + 1);
    return info->length;
}

int ronny_unpack(ronny_dialect dialect, const uint8_t *frame, size_t length, ronny_message *out)
{
    ronny_msg_id id;
    const ronny_message_info *info;
    if (length == 0)
        return 0;
    id = ronny_lookup(dialect, frame[0]);
    info = ronny_info(id);
    if (!info || length != info->length)
        return 0;
    out->id = (uint8_t)id;
    return ronny_read_payload(info->payload, frame + 1, out) != 0;
}
