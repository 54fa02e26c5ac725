#include "tests/protocol/event_log.hpp"

#include <algorithm>
#include <sstream>

namespace ronny::test {

bool messagesEqual(const ronny_message &a, const ronny_message &b)
{
    if (a.id != b.id)
        return false;
    const ronny_message_info *info = ronny_info(static_cast<ronny_msg_id>(a.id));
    if (!info)
        return false;
    switch (info->payload) {
    case RONNY_PAYLOAD_COORDINATES:
        return a.u.coordinates.x == b.u.coordinates.x && a.u.coordinates.y == b.u.coordinates.y;
    case RONNY_PAYLOAD_DISTANCES:
        return std::equal(a.u.distances_mm, a.u.distances_mm + RONNY_IR_COUNT, b.u.distances_mm);
    case RONNY_PAYLOAD_ODOMETRY:
        return a.u.odometry.distance_mm == b.u.odometry.distance_mm &&
               a.u.odometry.rotation_deg == b.u.odometry.rotation_deg;
    case RONNY_PAYLOAD_DISTANCE_ONLY:
        return a.u.odometry.distance_mm == b.u.odometry.distance_mm;
    case RONNY_PAYLOAD_BYTE:
        return a.u.value == b.u.value;
    case RONNY_PAYLOAD_SIGNED_BYTE:
        return a.u.signed_value == b.u.signed_value;
    case RONNY_PAYLOAD_BUS_ERROR:
        return a.u.bus_header == b.u.bus_header;
    case RONNY_PAYLOAD_REGULATOR:
        return a.u.regulator.kp_byte == b.u.regulator.kp_byte &&
               a.u.regulator.kd_byte == b.u.regulator.kd_byte &&
               a.u.regulator.trim == b.u.regulator.trim;
    case RONNY_PAYLOAD_BUS_HEALTH:
        return a.u.bus_health.arbitration_lost == b.u.bus_health.arbitration_lost &&
               a.u.bus_health.retries == b.u.bus_health.retries &&
               a.u.bus_health.dropped_frames == b.u.bus_health.dropped_frames &&
               a.u.bus_health.uart_overruns == b.u.bus_health.uart_overruns;
    case RONNY_PAYLOAD_MISSION_PHASE:
        return a.u.mission_phase.phase == b.u.mission_phase.phase &&
               a.u.mission_phase.x == b.u.mission_phase.x && a.u.mission_phase.y == b.u.mission_phase.y;
    case RONNY_PAYLOAD_CALIBRATION_WRITE:
        return a.u.calibration_write.field == b.u.calibration_write.field &&
               a.u.calibration_write.value == b.u.calibration_write.value;
    case RONNY_PAYLOAD_CALIBRATION:
        return a.u.calibration.status == b.u.calibration.status &&
               a.u.calibration.version == b.u.calibration.version &&
               a.u.calibration.field == b.u.calibration.field && a.u.calibration.value == b.u.calibration.value;
    default:
        return true; // no fields
    }
}

std::string describeMessage(const ronny_message &message)
{
    std::ostringstream out;
    out << ronny_message_name(static_cast<ronny_msg_id>(message.id)) << "{";
    const ronny_message_info *info = ronny_info(static_cast<ronny_msg_id>(message.id));
    switch (info ? int(info->payload) : int(RONNY_PAYLOAD_NONE)) {
    case RONNY_PAYLOAD_COORDINATES:
        out << "x=" << int(message.u.coordinates.x) << " y=" << int(message.u.coordinates.y);
        break;
    case RONNY_PAYLOAD_DISTANCES:
        for (int i = 0; i < RONNY_IR_COUNT; ++i)
            out << (i ? " " : "") << message.u.distances_mm[i];
        break;
    case RONNY_PAYLOAD_ODOMETRY:
    case RONNY_PAYLOAD_DISTANCE_ONLY:
        out << "distance=" << int(message.u.odometry.distance_mm)
            << " rotation=" << int(message.u.odometry.rotation_deg);
        break;
    case RONNY_PAYLOAD_BYTE:
        out << "value=" << int(message.u.value);
        break;
    case RONNY_PAYLOAD_SIGNED_BYTE:
        out << "value=" << int(message.u.signed_value);
        break;
    case RONNY_PAYLOAD_BUS_ERROR:
        out << "bus_header=" << int(message.u.bus_header);
        break;
    case RONNY_PAYLOAD_REGULATOR:
        out << "kp=" << int(message.u.regulator.kp_byte) << " kd=" << int(message.u.regulator.kd_byte)
            << " trim=" << int(message.u.regulator.trim);
        break;
    case RONNY_PAYLOAD_BUS_HEALTH:
        out << "arbitration_lost=" << message.u.bus_health.arbitration_lost
            << " retries=" << message.u.bus_health.retries
            << " dropped_frames=" << message.u.bus_health.dropped_frames
            << " uart_overruns=" << message.u.bus_health.uart_overruns;
        break;
    case RONNY_PAYLOAD_MISSION_PHASE:
        out << "phase=" << int(message.u.mission_phase.phase) << " x=" << int(message.u.mission_phase.x)
            << " y=" << int(message.u.mission_phase.y);
        break;
    case RONNY_PAYLOAD_CALIBRATION_WRITE:
        out << "field=" << int(message.u.calibration_write.field)
            << " value=" << message.u.calibration_write.value;
        break;
    case RONNY_PAYLOAD_CALIBRATION:
        out << "status=" << int(message.u.calibration.status) << " version=" << int(message.u.calibration.version)
            << " field=" << int(message.u.calibration.field) << " value=" << message.u.calibration.value;
        break;
    default:
        break;
    }
    out << "}";
    return out.str();
}

bool operator==(const LoggedEvent &a, const LoggedEvent &b)
{
    if (a.kind != b.kind || a.header != b.header || a.offset != b.offset || a.frame != b.frame)
        return false;
    if (a.kind == RONNY_EVENT_ERROR)
        return a.error == b.error;
    return messagesEqual(a.message, b.message);
}

void PrintTo(const LoggedEvent &event, std::ostream *out)
{
    if (event.kind == RONNY_EVENT_ERROR)
        *out << "error " << ronny_error_name(static_cast<ronny_error_kind>(event.error));
    else
        *out << "message " << describeMessage(event.message);
    *out << " @" << event.offset << " header 0x" << std::hex << int(event.header) << " frame [";
    for (uint8_t byte : event.frame)
        *out << " " << int(byte);
    *out << " ]" << std::dec;
}

void logEvent(void *context, const ronny_event *event)
{
    auto *events = static_cast<std::vector<LoggedEvent> *>(context);
    LoggedEvent copy;
    copy.kind = event->kind;
    copy.error = event->kind == RONNY_EVENT_ERROR ? event->error : 0;
    copy.header = event->header;
    copy.offset = event->offset;
    if (event->frame)
        copy.frame.assign(event->frame, event->frame + event->length);
    if (event->kind == RONNY_EVENT_MESSAGE)
        copy.message = event->message;
    events->push_back(copy);
}

DecodeResult decodeInChunks(ronny_dialect dialect, const Bytes &stream,
                            const std::vector<size_t> &chunkSizes)
{
    DecodeResult result;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, dialect);
    size_t position = 0;
    for (size_t size : chunkSizes) {
        size = std::min(size, stream.size() - position);
        ronny_decoder_feed(&decoder, stream.data() + position, size, logEvent, &result.events);
        position += size;
    }
    if (position < stream.size())
        ronny_decoder_feed(&decoder, stream.data() + position, stream.size() - position, logEvent,
                           &result.events);
    ronny_decoder_finish(&decoder, logEvent, &result.events);
    result.counters = decoder.counters;
    return result;
}

DecodeResult decodeWhole(ronny_dialect dialect, const Bytes &stream)
{
    return decodeInChunks(dialect, stream, {});
}

DecodeResult decodeByteByByte(ronny_dialect dialect, const Bytes &stream)
{
    DecodeResult result;
    ronny_decoder decoder;
    ronny_decoder_init(&decoder, dialect);
    for (uint8_t byte : stream)
        ronny_decoder_feed_byte(&decoder, byte, logEvent, &result.events);
    ronny_decoder_finish(&decoder, logEvent, &result.events);
    result.counters = decoder.counters;
    return result;
}

bool operator==(const Seen &a, const Seen &b)
{
    return a.isError == b.isError && a.what == b.what && a.offset == b.offset &&
           a.header == b.header;
}

void PrintTo(const Seen &seen, std::ostream *out)
{
    if (seen.isError)
        *out << "error " << ronny_error_name(static_cast<ronny_error_kind>(seen.what));
    else
        *out << "message " << ronny_message_name(static_cast<ronny_msg_id>(seen.what));
    *out << " @" << seen.offset << " header 0x" << std::hex << int(seen.header) << std::dec;
}

Seen message(ronny_msg_id id, uint64_t offset, uint8_t header)
{
    return Seen{false, id, offset, header};
}

Seen error(ronny_error_kind kind, uint64_t offset, uint8_t header)
{
    return Seen{true, kind, offset, header};
}

std::vector<Seen> summarize(const std::vector<LoggedEvent> &events)
{
    std::vector<Seen> seen;
    for (const LoggedEvent &event : events) {
        if (event.kind == RONNY_EVENT_ERROR)
            seen.push_back(error(static_cast<ronny_error_kind>(event.error), event.offset,
                                 event.header));
        else
            seen.push_back(message(static_cast<ronny_msg_id>(event.message.id), event.offset,
                                   event.header));
    }
    return seen;
}

size_t bytesAccountedFor(const LoggedEvent &event)
{
    if (event.kind == RONNY_EVENT_ERROR && event.error != RONNY_ERROR_TRUNCATED)
        return 1;
    return event.frame.size();
}

} // namespace ronny::test
