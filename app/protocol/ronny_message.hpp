// The C++ face of the protocol library for the ground station and the tools:
// typed messages (one type per table entry, generated from ronny_message_table.h)
// and a decoder that returns events. Their JSON face is
// ronny_message_json.hpp, so code that never prints JSON never reads
// nlohmann/json.
#ifndef RONNY_MESSAGE_HPP
#define RONNY_MESSAGE_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "protocol/ronny_protocol.h"

namespace ronny {

// Field sets, one per payload shape.
struct NoFields {};
struct Coordinates {
    int x = 0;
    int y = 0;
};
struct Distances {
    std::array<uint16_t, RONNY_IR_COUNT> mm{};
};
struct Odometry {
    int distance_mm = 0;
    int rotation_deg = 0;
};
struct DistanceOnly {
    int distance_mm = 0;
};
struct ByteValue {
    int value = 0;
};
struct SignedByteValue {
    int value = 0;
};
struct BusError {
    int bus_header = 0;
};
struct RegulatorValues {
    int kp = 0; // the byte: KP in units of 32
    int kd = 0; // the byte: KD in units of 32
    int trim = 0;
};
struct BusHealth {
    int arbitration_lost = 0;
    int retries = 0;
    int dropped_frames = 0;
    int uart_overruns = 0;
};
struct MissionPhaseFields {
    int phase = 0; // ronny_mission_phase
    int x = 0;     // the square the robot is in
    int y = 0;
};
struct CalibrationWriteFields {
    int field = 0; // RONNY_CONTROL_CAL_* or RONNY_SENSOR_CAL_* (by the message), 0: the block
    int value = 0; // int16
};
struct CalibrationFields {
    int status = 0;  // ronny_calibration_status
    int version = 0; // the block's layout version as stored
    int field = 0;   // as in CalibrationWriteFields
    int value = 0;   // int16: the value in use (field 0: the number of fields)
};

namespace detail {
template <ronny_payload P> struct FieldsOfPayload;
template <> struct FieldsOfPayload<RONNY_PAYLOAD_NONE> { using type = NoFields; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_COORDINATES> { using type = Coordinates; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_DISTANCES> { using type = Distances; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_ODOMETRY> { using type = Odometry; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_DISTANCE_ONLY> { using type = DistanceOnly; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_BYTE> { using type = ByteValue; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_SIGNED_BYTE> { using type = SignedByteValue; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_BUS_ERROR> { using type = BusError; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_REGULATOR> { using type = RegulatorValues; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_BUS_HEALTH> { using type = BusHealth; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_MISSION_PHASE> { using type = MissionPhaseFields; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_CALIBRATION_WRITE> { using type = CalibrationWriteFields; };
template <> struct FieldsOfPayload<RONNY_PAYLOAD_CALIBRATION> { using type = CalibrationFields; };

template <ronny_msg_id Id> struct PayloadOf;
#define RONNY_X_PAYLOAD_OF(ident, fn, header, name, from, to, payload, cast) \
    template <> struct PayloadOf<RONNY_MSG_##ident> {                       \
        static constexpr ronny_payload value = RONNY_PAYLOAD_##payload;     \
    };
RONNY_MESSAGES_ALL(RONNY_X_PAYLOAD_OF)
#undef RONNY_X_PAYLOAD_OF
} // namespace detail

// The message type of one table entry, e.g. Msg<RONNY_MSG_POSITION> has x, y.
template <ronny_msg_id Id>
struct Msg : detail::FieldsOfPayload<detail::PayloadOf<Id>::value>::type {
    static constexpr ronny_msg_id id = Id;
};

// Any message of the table.
#define RONNY_X_VARIANT_ALT(ident, fn, header, name, from, to, payload, cast) , Msg<RONNY_MSG_##ident>
using Message = std::variant<std::monostate RONNY_MESSAGES_ALL(RONNY_X_VARIANT_ALT)>;
#undef RONNY_X_VARIANT_ALT

// The fields of a message already known to be of type Id (by idOf or a
// switch on it); std::bad_variant_access otherwise.
template <ronny_msg_id Id> const Msg<Id> &as(const Message &message)
{
    return std::get<Msg<Id>>(message);
}

// Table facts of a message value.
ronny_msg_id idOf(const Message &message);   // RONNY_MSG_COUNT for monostate
std::string nameOf(const Message &message);  // "position"
uint8_t headerOf(const Message &message);

// Conversion to and from the C representation.
Message fromC(const ronny_message &message);
ronny_message toC(const Message &message);

// The frame of a message; throws std::invalid_argument when it cannot be
// encoded (a field out of range).
std::vector<uint8_t> encode(const Message &message);

// One decoded item of a stream: a message or an error, with its offset.
struct Event {
    bool isError = false;
    ronny_error_kind error = RONNY_ERROR_UNKNOWN_HEADER;
    uint64_t offset = 0;
    uint8_t header = 0;
    std::vector<uint8_t> frame; // raw bytes of the frame (or of the error)
    Message message;
};

// The streaming decoder with a vector-returning face.
class Decoder {
public:
    explicit Decoder(ronny_dialect dialect = RONNY_DIALECT_STANDARD);
    void feed(const uint8_t *data, size_t length, std::vector<Event> &out);
    std::vector<Event> feed(const std::vector<uint8_t> &bytes);
    void finish(std::vector<Event> &out);
    const ronny_decoder_counters &counters() const { return decoder_.counters; }
    ronny_dialect dialect() const { return static_cast<ronny_dialect>(decoder_.dialect); }

private:
    ronny_decoder decoder_;
};

Event eventFromC(const ronny_event &event);

// "0x4f"
std::string hexByte(uint8_t byte);

// The unit whose calibration a calibration message (0x39, 0xCD, 0xCE, 0x71,
// 0xD2, 0xD3) writes, asks for or reports: RONNY_MODULE_CONTROL or
// RONNY_MODULE_SENSOR; RONNY_MODULE_PC for any other message.
ronny_module calibrationUnitOf(ronny_msg_id id);
// The name of a calibration field of that unit ("motor_trim", "block" for
// 0), "?" when the unit has no such field.
std::string calibrationFieldName(ronny_module unit, int field);
// The field of that unit with this name; -1 when there is none.
int calibrationFieldByName(ronny_module unit, const std::string &name);

// A dialect's name on command lines, in recordings and settings:
// "standard" or "2015".
const char *dialectName(ronny_dialect dialect);
// The dialect of such a name; nothing for any other word.
std::optional<ronny_dialect> dialectNamed(const std::string &name);

} // namespace ronny

#endif // RONNY_MESSAGE_HPP
