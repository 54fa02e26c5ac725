// Messages and events as JSON objects: the format of `ronny decode` and
// `ronny encode` (docs/protocol.md).
#include "protocol/ronny_message_json.hpp"

#include <cstring>
#include <type_traits>

namespace ronny {
namespace {

using ordered = nlohmann::ordered_json;

void putFields(ordered &, const NoFields &) {}
void putFields(ordered &j, const Coordinates &f)
{
    j["x"] = f.x;
    j["y"] = f.y;
}
void putFields(ordered &j, const Distances &f)
{
    for (unsigned i = 0; i < RONNY_IR_COUNT; ++i)
        j[ronny_ir_sensor_name(i)] = f.mm[i];
}
void putFields(ordered &j, const Odometry &f)
{
    j["distance_mm"] = f.distance_mm;
    j["rotation_deg"] = f.rotation_deg;
}
void putFields(ordered &j, const DistanceOnly &f) { j["distance_mm"] = f.distance_mm; }
void putFields(ordered &j, const ByteValue &f) { j["value"] = f.value; }
void putFields(ordered &j, const SignedByteValue &f) { j["value"] = f.value; }
void putFields(ordered &j, const BusError &f)
{
    j["bus_header"] = hexByte(static_cast<uint8_t>(f.bus_header));
}

void putFields(ordered &j, const RegulatorValues &f)
{
    j["kp"] = f.kp;
    j["kd"] = f.kd;
    j["trim"] = f.trim;
}
void putFields(ordered &j, const BusHealth &f)
{
    j["arbitration_lost"] = f.arbitration_lost;
    j["retries"] = f.retries;
    j["dropped_frames"] = f.dropped_frames;
    j["uart_overruns"] = f.uart_overruns;
}
// The phase by its name, like a header by its hex form: what a reader wants.
void putFields(ordered &j, const MissionPhaseFields &f)
{
    j["phase"] = ronny_mission_phase_name(static_cast<unsigned>(f.phase));
    j["x"] = f.x;
    j["y"] = f.y;
}
// The calibration read-back's status by its name; the field's name comes
// with the message (putUnitFieldName below), since it depends on the unit.
void putFields(ordered &j, const CalibrationWriteFields &f)
{
    j["field"] = f.field;
    j["value"] = f.value;
}
void putFields(ordered &j, const CalibrationFields &f)
{
    j["status"] = ronny_calibration_status_name(static_cast<unsigned>(f.status));
    j["version"] = f.version;
    j["field"] = f.field;
    j["value"] = f.value;
}

// A calibration field by its name in its unit's list; a byte the unit has no
// name for stays a number (the decoder shows what came, it does not judge).
template <typename M> void putUnitFieldName(ordered &j, const M &m)
{
    if constexpr (std::is_base_of_v<CalibrationWriteFields, M> || std::is_base_of_v<CalibrationFields, M>) {
        const std::string name = calibrationFieldName(calibrationUnitOf(M::id), m.field);
        if (name != "?")
            j["field"] = name;
    }
}

// An integer field within [low, high]; accepts "0x.." strings too, since
// headers are written that way.
int getInt(const nlohmann::json &j, const char *key, long low, long high)
{
    auto it = j.find(key);
    if (it == j.end())
        throw std::invalid_argument(std::string("missing field \"") + key + "\"");
    const auto outside = [&](const std::string &shown) {
        return std::invalid_argument(std::string("field \"") + key + "\" = " + shown + " is outside " +
                                     std::to_string(low) + ".." + std::to_string(high));
    };
    long value = 0;
    if (it->is_number_unsigned() && it->get<unsigned long long>() > static_cast<unsigned long long>(high)) {
        // Shown as given, not wrapped into a negative long.
        throw outside(std::to_string(it->get<unsigned long long>()));
    } else if (it->is_number_integer()) {
        value = it->get<long>();
    } else if (it->is_string()) {
        const std::string text = it->get<std::string>();
        std::size_t used = 0;
        try {
            value = std::stol(text, &used, 0);
        } catch (const std::exception &) {
            used = 0;
        }
        if (used == 0 || used != text.size())
            throw std::invalid_argument(std::string("field \"") + key + "\" is not a number");
    } else {
        throw std::invalid_argument(std::string("field \"") + key + "\" is not an integer");
    }
    if (value < low || value > high)
        throw outside(std::to_string(value));
    return static_cast<int>(value);
}

void getFields(const nlohmann::json &, NoFields &) {}
void getFields(const nlohmann::json &j, Coordinates &f)
{
    f.x = getInt(j, "x", 0, RONNY_MAP_MAX_COORDINATE);
    f.y = getInt(j, "y", 0, RONNY_MAP_MAX_COORDINATE);
}
void getFields(const nlohmann::json &j, Distances &f)
{
    for (unsigned i = 0; i < RONNY_IR_COUNT; ++i)
        f.mm[i] = static_cast<uint16_t>(getInt(j, ronny_ir_sensor_name(i), 0, 65535));
}
void getFields(const nlohmann::json &j, Odometry &f)
{
    f.distance_mm = getInt(j, "distance_mm", -128, 127);
    f.rotation_deg = getInt(j, "rotation_deg", -128, 127);
}
void getFields(const nlohmann::json &j, DistanceOnly &f)
{
    f.distance_mm = getInt(j, "distance_mm", -128, 127);
}
void getFields(const nlohmann::json &j, ByteValue &f) { f.value = getInt(j, "value", 0, 255); }
void getFields(const nlohmann::json &j, SignedByteValue &f)
{
    f.value = getInt(j, "value", -128, 127);
}
void getFields(const nlohmann::json &j, BusError &f)
{
    f.bus_header = getInt(j, "bus_header", 0, 255);
}

void getFields(const nlohmann::json &j, RegulatorValues &f)
{
    f.kp = getInt(j, "kp", 0, 255);
    f.kd = getInt(j, "kd", 0, 255);
    f.trim = getInt(j, "trim", -128, 127);
}
void getFields(const nlohmann::json &j, BusHealth &f)
{
    f.arbitration_lost = getInt(j, "arbitration_lost", 0, 65535);
    f.retries = getInt(j, "retries", 0, 65535);
    f.dropped_frames = getInt(j, "dropped_frames", 0, 65535);
    f.uart_overruns = getInt(j, "uart_overruns", 0, 65535);
}

// A phase by its name ("search") or its number.
int getPhase(const nlohmann::json &j)
{
    auto it = j.find("phase");
    if (it != j.end() && it->is_string()) {
        const std::string name = it->get<std::string>();
        for (unsigned phase = 0; phase < RONNY_MISSION_PHASE_COUNT; ++phase)
            if (name == ronny_mission_phase_name(phase))
                return static_cast<int>(phase);
        throw std::invalid_argument("field \"phase\" = \"" + name + "\" is not a mission phase");
    }
    return getInt(j, "phase", 0, RONNY_MISSION_PHASE_COUNT - 1);
}

void getFields(const nlohmann::json &j, MissionPhaseFields &f)
{
    f.phase = getPhase(j);
    f.x = getInt(j, "x", 0, RONNY_MAP_MAX_COORDINATE);
    f.y = getInt(j, "y", 0, RONNY_MAP_MAX_COORDINATE);
}

// A calibration status by its name ("ok") or its number.
int getCalibrationStatus(const nlohmann::json &j)
{
    auto it = j.find("status");
    if (it != j.end() && it->is_string()) {
        const std::string name = it->get<std::string>();
        for (unsigned status = 0; status < RONNY_CALIBRATION_STATUS_COUNT; ++status)
            if (name == ronny_calibration_status_name(status))
                return static_cast<int>(status);
        throw std::invalid_argument("field \"status\" = \"" + name + "\" is not a calibration status");
    }
    return getInt(j, "status", 0, RONNY_CALIBRATION_STATUS_COUNT - 1);
}

// A calibration field by its name in the unit's list, or a number 0..255.
int getCalibrationField(const nlohmann::json &j, ronny_module unit)
{
    auto it = j.find("field");
    if (it != j.end() && it->is_string()) {
        const std::string name = it->get<std::string>();
        const int field = calibrationFieldByName(unit, name);
        if (field < 0)
            throw std::invalid_argument("field \"field\" = \"" + name + "\" is not a calibration field of the " +
                                        ronny_module_name(unit) + " unit");
        return field;
    }
    return getInt(j, "field", 0, 255);
}

template <typename M> void getFieldsOf(const nlohmann::json &j, M &m)
{
    if constexpr (std::is_base_of_v<CalibrationWriteFields, M>) {
        m.field = getCalibrationField(j, calibrationUnitOf(M::id));
        m.value = getInt(j, "value", -32768, 32767);
    } else if constexpr (std::is_base_of_v<CalibrationFields, M>) {
        m.status = getCalibrationStatus(j);
        m.version = getInt(j, "version", 0, 255);
        m.field = getCalibrationField(j, calibrationUnitOf(M::id));
        m.value = getInt(j, "value", -32768, 32767);
    } else {
        getFields(j, m);
    }
}

// The table entry called `name` that the dialect decodes (the "odometry" of
// the standard dialect and of the 2015 dialect are different entries).
ronny_msg_id idForName(const std::string &name, ronny_dialect dialect)
{
    for (int id = 0; id < RONNY_MSG_COUNT; ++id) {
        const auto msgId = static_cast<ronny_msg_id>(id);
        if (name == ronny_message_name(msgId) && ronny_lookup(dialect, ronny_info(msgId)->header) == msgId)
            return msgId;
    }
    return RONNY_MSG_COUNT;
}

Message messageWithId(ronny_msg_id id)
{
    ronny_message blank;
    std::memset(&blank, 0, sizeof blank);
    blank.id = static_cast<uint8_t>(id);
    return fromC(blank);
}

} // namespace

ordered fieldsToJson(const Message &message)
{
    ordered j;
    j["type"] = nameOf(message);
    std::visit(
        [&j](const auto &m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>) {
                putFields(j, m);
                putUnitFieldName(j, m);
            }
        },
        message);
    return j;
}

ordered toJson(const Event &event)
{
    ordered j;
    if (event.isError) {
        j["type"] = "error";
        j["kind"] = ronny_error_name(event.error);
        j["offset"] = event.offset;
        j["byte"] = hexByte(event.header);
        return j;
    }
    j["offset"] = event.offset;
    j["header"] = hexByte(event.header);
    j["type"] = nameOf(event.message);
    j["from"] = ronny_module_name(RONNY_HEADER_SENDER(event.header));
    j["to"] = ronny_module_name(RONNY_HEADER_RECEIVER(event.header));
    ordered fields = fieldsToJson(event.message);
    for (auto it = fields.begin(); it != fields.end(); ++it)
        if (it.key() != "type")
            j[it.key()] = it.value();
    return j;
}

Message fromJson(const nlohmann::json &object, ronny_dialect dialect)
{
    if (!object.is_object())
        throw std::invalid_argument("not a JSON object");
    auto type = object.find("type");
    if (type == object.end() || !type->is_string())
        throw std::invalid_argument("missing \"type\"");
    const std::string name = type->get<std::string>();
    const ronny_msg_id id = idForName(name, dialect);
    if (id == RONNY_MSG_COUNT)
        // Quoted as JSON: a NUL or a terminal's control character in the
        // name is shown escaped, not cut or obeyed.
        throw std::invalid_argument("unknown message type " + nlohmann::json(name).dump() +
                                    (dialect == RONNY_DIALECT_2015 ? " in the 2015 dialect" : ""));
    if (auto header = object.find("header"); header != object.end()) {
        const int given = getInt(object, "header", 0, 255);
        if (given != ronny_info(id)->header)
            throw std::invalid_argument("\"header\" " + hexByte(static_cast<uint8_t>(given)) +
                                        " does not match type \"" + name + "\" (" +
                                        hexByte(ronny_info(id)->header) + ")");
    }
    Message message = messageWithId(id);
    std::visit(
        [&object](auto &m) {
            if constexpr (!std::is_same_v<std::decay_t<decltype(m)>, std::monostate>)
                getFieldsOf(object, m);
        },
        message);
    return message;
}

} // namespace ronny
