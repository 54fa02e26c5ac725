// Typed messages <-> the C representation, encoding and the event decoder.
#include "protocol/ronny_message.hpp"

#include <cstring>
#include <type_traits>

namespace ronny {
namespace {

void readFields(NoFields &, const ronny_message &) {}
void readFields(Coordinates &f, const ronny_message &m)
{
    f.x = m.u.coordinates.x;
    f.y = m.u.coordinates.y;
}
void readFields(Distances &f, const ronny_message &m)
{
    std::memcpy(f.mm.data(), m.u.distances_mm, sizeof m.u.distances_mm);
}
void readFields(Odometry &f, const ronny_message &m)
{
    f.distance_mm = m.u.odometry.distance_mm;
    f.rotation_deg = m.u.odometry.rotation_deg;
}
void readFields(DistanceOnly &f, const ronny_message &m) { f.distance_mm = m.u.odometry.distance_mm; }
void readFields(ByteValue &f, const ronny_message &m) { f.value = m.u.value; }
void readFields(SignedByteValue &f, const ronny_message &m) { f.value = m.u.signed_value; }
void readFields(BusError &f, const ronny_message &m) { f.bus_header = m.u.bus_header; }
void readFields(RegulatorValues &f, const ronny_message &m)
{
    f.kp = m.u.regulator.kp_byte;
    f.kd = m.u.regulator.kd_byte;
    f.trim = m.u.regulator.trim;
}
void readFields(BusHealth &f, const ronny_message &m)
{
    f.arbitration_lost = m.u.bus_health.arbitration_lost;
    f.retries = m.u.bus_health.retries;
    f.dropped_frames = m.u.bus_health.dropped_frames;
    f.uart_overruns = m.u.bus_health.uart_overruns;
}
void readFields(MissionPhaseFields &f, const ronny_message &m)
{
    f.phase = m.u.mission_phase.phase;
    f.x = m.u.mission_phase.x;
    f.y = m.u.mission_phase.y;
}
void readFields(CalibrationWriteFields &f, const ronny_message &m)
{
    f.field = m.u.calibration_write.field;
    f.value = m.u.calibration_write.value;
}
void readFields(CalibrationFields &f, const ronny_message &m)
{
    f.status = m.u.calibration.status;
    f.version = m.u.calibration.version;
    f.field = m.u.calibration.field;
    f.value = m.u.calibration.value;
}

// Writing narrows ints to the wire's widths; encode() rejects values that do
// not fit before they get here.
void writeFields(const NoFields &, ronny_message &) {}
void writeFields(const Coordinates &f, ronny_message &m)
{
    m.u.coordinates.x = static_cast<uint8_t>(f.x);
    m.u.coordinates.y = static_cast<uint8_t>(f.y);
}
void writeFields(const Distances &f, ronny_message &m)
{
    std::memcpy(m.u.distances_mm, f.mm.data(), sizeof m.u.distances_mm);
}
void writeFields(const Odometry &f, ronny_message &m)
{
    m.u.odometry.distance_mm = static_cast<int8_t>(f.distance_mm);
    m.u.odometry.rotation_deg = static_cast<int8_t>(f.rotation_deg);
}
void writeFields(const DistanceOnly &f, ronny_message &m)
{
    m.u.odometry.distance_mm = static_cast<int8_t>(f.distance_mm);
}
void writeFields(const ByteValue &f, ronny_message &m) { m.u.value = static_cast<uint8_t>(f.value); }
void writeFields(const SignedByteValue &f, ronny_message &m)
{
    m.u.signed_value = static_cast<int8_t>(f.value);
}
void writeFields(const BusError &f, ronny_message &m)
{
    m.u.bus_header = static_cast<uint8_t>(f.bus_header);
}

void writeFields(const RegulatorValues &f, ronny_message &m)
{
    m.u.regulator.kp_byte = static_cast<uint8_t>(f.kp);
    m.u.regulator.kd_byte = static_cast<uint8_t>(f.kd);
    m.u.regulator.trim = static_cast<int8_t>(f.trim);
}
void writeFields(const BusHealth &f, ronny_message &m)
{
    m.u.bus_health.arbitration_lost = static_cast<uint16_t>(f.arbitration_lost);
    m.u.bus_health.retries = static_cast<uint16_t>(f.retries);
    m.u.bus_health.dropped_frames = static_cast<uint16_t>(f.dropped_frames);
    m.u.bus_health.uart_overruns = static_cast<uint16_t>(f.uart_overruns);
}
void writeFields(const MissionPhaseFields &f, ronny_message &m)
{
    m.u.mission_phase.phase = static_cast<uint8_t>(f.phase);
    m.u.mission_phase.x = static_cast<uint8_t>(f.x);
    m.u.mission_phase.y = static_cast<uint8_t>(f.y);
}
void writeFields(const CalibrationWriteFields &f, ronny_message &m)
{
    m.u.calibration_write.field = static_cast<uint8_t>(f.field);
    m.u.calibration_write.value = static_cast<int16_t>(f.value);
}
void writeFields(const CalibrationFields &f, ronny_message &m)
{
    m.u.calibration.status = static_cast<uint8_t>(f.status);
    m.u.calibration.version = static_cast<uint8_t>(f.version);
    m.u.calibration.field = static_cast<uint8_t>(f.field);
    m.u.calibration.value = static_cast<int16_t>(f.value);
}

bool inRange(int value, int low, int high) { return value >= low && value <= high; }

// Whether every field fits its wire width (coordinates are checked by the C
// library's own validity rule).
bool fitsWire(const NoFields &) { return true; }
bool fitsWire(const Coordinates &f) { return inRange(f.x, 0, 255) && inRange(f.y, 0, 255); }
bool fitsWire(const Distances &) { return true; }
bool fitsWire(const Odometry &f)
{
    return inRange(f.distance_mm, -128, 127) && inRange(f.rotation_deg, -128, 127);
}
bool fitsWire(const DistanceOnly &f) { return inRange(f.distance_mm, -128, 127); }
bool fitsWire(const ByteValue &f) { return inRange(f.value, 0, 255); }
bool fitsWire(const SignedByteValue &f) { return inRange(f.value, -128, 127); }
bool fitsWire(const BusError &f) { return inRange(f.bus_header, 0, 255); }
bool fitsWire(const RegulatorValues &f)
{
    return inRange(f.kp, 0, 255) && inRange(f.kd, 0, 255) && inRange(f.trim, -128, 127);
}
bool fitsWire(const BusHealth &f)
{
    return inRange(f.arbitration_lost, 0, 65535) && inRange(f.retries, 0, 65535) &&
           inRange(f.dropped_frames, 0, 65535) && inRange(f.uart_overruns, 0, 65535);
}
bool fitsWire(const MissionPhaseFields &f)
{
    return inRange(f.phase, 0, RONNY_MISSION_PHASE_COUNT - 1) && inRange(f.x, 0, 255) && inRange(f.y, 0, 255);
}
bool fitsWire(const CalibrationWriteFields &f)
{
    return inRange(f.field, 0, 255) && inRange(f.value, -32768, 32767);
}
bool fitsWire(const CalibrationFields &f)
{
    return inRange(f.status, 0, RONNY_CALIBRATION_STATUS_COUNT - 1) && inRange(f.version, 0, 255) &&
           inRange(f.field, 0, 255) && inRange(f.value, -32768, 32767);
}

void collectEvent(void *context, const ronny_event *event)
{
    static_cast<std::vector<Event> *>(context)->push_back(eventFromC(*event));
}

} // namespace

ronny_msg_id idOf(const Message &message)
{
    return std::visit(
        [](const auto &m) -> ronny_msg_id {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, std::monostate>)
                return RONNY_MSG_COUNT;
            else
                return T::id;
        },
        message);
}

std::string nameOf(const Message &message) { return ronny_message_name(idOf(message)); }

uint8_t headerOf(const Message &message)
{
    const ronny_message_info *info = ronny_info(idOf(message));
    return info ? info->header : 0;
}

Message fromC(const ronny_message &message)
{
    switch (message.id) {
#define RONNY_X_FROM_C(ident, fn, header, name, from, to, payload, cast) \
    case RONNY_MSG_##ident: {                                            \
        Msg<RONNY_MSG_##ident> typed;                                    \
        readFields(typed, message);                                      \
        return typed;                                                    \
    }
        RONNY_MESSAGES_ALL(RONNY_X_FROM_C)
#undef RONNY_X_FROM_C
    default:
        return std::monostate{};
    }
}

ronny_message toC(const Message &message)
{
    ronny_message out;
    std::memset(&out, 0, sizeof out);
    out.id = RONNY_MSG_COUNT;
    std::visit(
        [&out](const auto &m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (!std::is_same_v<T, std::monostate>) {
                out.id = T::id;
                writeFields(m, out);
            }
        },
        message);
    return out;
}

std::vector<uint8_t> encode(const Message &message)
{
    const bool fits = std::visit(
        [](const auto &m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, std::monostate>)
                return false;
            else
                return fitsWire(m);
        },
        message);
    if (!fits)
        throw std::invalid_argument("a field does not fit its byte on the wire");
    ronny_message c = toC(message);
    std::vector<uint8_t> frame(RONNY_MAX_FRAME);
    size_t length = ronny_pack(&c, frame.data(), frame.size());
    if (length == 0)
        throw std::invalid_argument("a map coordinate is above " +
                                    std::to_string(RONNY_MAP_MAX_COORDINATE));
    frame.resize(length);
    return frame;
}

Event eventFromC(const ronny_event &event)
{
    Event out;
    out.isError = event.kind == RONNY_EVENT_ERROR;
    out.error = static_cast<ronny_error_kind>(event.error);
    out.offset = event.offset;
    out.header = event.header;
    out.frame.assign(event.frame, event.frame + event.length);
    if (!out.isError)
        out.message = fromC(event.message);
    return out;
}

Decoder::Decoder(ronny_dialect dialect) { ronny_decoder_init(&decoder_, dialect); }

void Decoder::feed(const uint8_t *data, size_t length, std::vector<Event> &out)
{
    ronny_decoder_feed(&decoder_, data, length, collectEvent, &out);
}

std::vector<Event> Decoder::feed(const std::vector<uint8_t> &bytes)
{
    std::vector<Event> out;
    feed(bytes.data(), bytes.size(), out);
    return out;
}

void Decoder::finish(std::vector<Event> &out) { ronny_decoder_finish(&decoder_, collectEvent, &out); }

std::string hexByte(uint8_t byte)
{
    static const char digits[] = "0123456789abcdef";
    std::string text = "0x";
    text += digits[byte >> 4];
    text += digits[byte & 15];
    return text;
}

ronny_module calibrationUnitOf(ronny_msg_id id)
{
    const ronny_message_info *info = ronny_info(id);
    if (!info || (info->payload != RONNY_PAYLOAD_CALIBRATION && info->payload != RONNY_PAYLOAD_CALIBRATION_WRITE &&
                  id != RONNY_MSG_REQUEST_CONTROL_CALIBRATION && id != RONNY_MSG_REQUEST_SENSOR_CALIBRATION))
        return RONNY_MODULE_PC;
    return static_cast<ronny_module>(info->from == RONNY_MODULE_PC ? info->to : info->from);
}

std::string calibrationFieldName(ronny_module unit, int field)
{
    if (field < 0)
        return "?";
    const auto index = static_cast<unsigned>(field);
    if (unit == RONNY_MODULE_CONTROL)
        return ronny_control_calibration_field_name(index);
    if (unit == RONNY_MODULE_SENSOR)
        return ronny_sensor_calibration_field_name(index);
    return "?";
}

int calibrationFieldByName(ronny_module unit, const std::string &name)
{
    const unsigned count = unit == RONNY_MODULE_CONTROL ? RONNY_CONTROL_CAL_COUNT
                           : unit == RONNY_MODULE_SENSOR ? RONNY_SENSOR_CAL_COUNT
                                                         : 0u;
    for (unsigned field = 0; field <= count && unit != RONNY_MODULE_PC; ++field)
        if (calibrationFieldName(unit, static_cast<int>(field)) == name)
            return static_cast<int>(field);
    return -1;
}

const char *dialectName(ronny_dialect dialect) { return dialect == RONNY_DIALECT_2015 ? "2015" : "standard"; }

std::optional<ronny_dialect> dialectNamed(const std::string &name)
{
    for (ronny_dialect dialect : {RONNY_DIALECT_STANDARD, RONNY_DIALECT_2015}) {
        if (name == dialectName(dialect)) {
            return dialect;
        }
    }
    return std::nullopt;
}

} // namespace ronny
