/* Payload shapes to bytes and back. Byte order is big-endian (high byte
 * first), as the 2015 firmware sent it. */
#include "ronny_protocol.h"

/* The two ASCII bytes that follow 'F' in the 2015 error report ("FEL"). */
#define BUS_ERROR_MARK_1 0x45u /* 'E' */
#define BUS_ERROR_MARK_2 0x4Cu /* 'L' */

static int coordinate_valid(uint8_t value)
{
    return value <= RONNY_MAP_MAX_COORDINATE;
}

int ronny_message_valid(const ronny_message *message)
{
    const ronny_message_info *info = ronny_info((ronny_msg_id)message->id);
    if (!info)
        return 0;
    if (info->payload == RONNY_PAYLOAD_COORDINATES)
        return coordinate_valid(message->u.coordinates.x) &&
               coordinate_valid(message->u.coordinates.y);
    return 1;
}

static void put_u16(uint16_t value, uint8_t *out)
{
    out[0] = (uint8_t)(value >> 8);
    out[1] = (uint8_t)(value & 0xFFu);
}

static uint16_t get_u16(const uint8_t *in)
{
    return (uint16_t)(((unsigned)in[0] << 8) | in[1]);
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
        out[0] = BUS_ERROR_MARK_1;
        out[1] = BUS_ERROR_MARK_2;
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

/* Two's complement byte to int8_t without implementation-defined conversion. */
static int8_t to_signed(uint8_t byte)
{
    return byte < 128u ? (int8_t)byte : (int8_t)((int)byte - 256);
}

/* Reads the payload; returns 0 when its marker bytes are wrong. */
static int get_payload(uint8_t payload, const uint8_t *in, ronny_message *out)
{
    unsigned i;
    switch (payload) {
    case RONNY_PAYLOAD_COORDINATES:
        out->u.coordinates.x = in[0];
        out->u.coordinates.y = in[1];
        return 1;
    case RONNY_PAYLOAD_DISTANCES:
        for (i = 0; i < RONNY_IR_COUNT; ++i)
            out->u.distances_mm[i] = get_u16(in + 2 * i);
        return 1;
    case RONNY_PAYLOAD_ODOMETRY:
        out->u.odometry.distance_mm = to_signed(in[0]);
        out->u.odometry.rotation_deg = to_signed(in[1]);
        return 1;
    case RONNY_PAYLOAD_DISTANCE_ONLY:
        out->u.odometry.distance_mm = to_signed(in[0]);
        out->u.odometry.rotation_deg = 0;
        return 1;
    case RONNY_PAYLOAD_BYTE:
        out->u.value = in[0];
        return 1;
    case RONNY_PAYLOAD_SIGNED_BYTE:
        out->u.signed_value = to_signed(in[0]);
        return 1;
    case RONNY_PAYLOAD_BUS_ERROR:
        out->u.bus_header = in[2];
        return in[0] == BUS_ERROR_MARK_1 && in[1] == BUS_ERROR_MARK_2;
    case RONNY_PAYLOAD_REGULATOR:
        out->u.regulator.kp_byte = in[0];
        out->u.regulator.kd_byte = in[1];
        out->u.regulator.trim = to_signed(in[2]);
        return 1;
    case RONNY_PAYLOAD_BUS_HEALTH:
        out->u.bus_health.arbitration_lost = get_u16(in);
        out->u.bus_health.retries = get_u16(in + 2);
        out->u.bus_health.dropped_frames = get_u16(in + 4);
        out->u.bus_health.uart_overruns = get_u16(in + 6);
        return 1;
    default: /* RONNY_PAYLOAD_NONE */
        return 1;
    }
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
    if (!get_payload(info->payload, frame + 1, out))
        return 0;
    return ronny_message_valid(out);
}
