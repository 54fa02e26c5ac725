/* Names of messages and errors, for JSON and user interfaces. A separate
 * object file so that firmware, which never prints names, does not carry them. */
#include "protocol/ronny_protocol.h"

static const char *const message_names[RONNY_MSG_COUNT] = {
#define RONNY_X_NAME(ident, fn, header, name, from, to, payload, cast) name,
    RONNY_MESSAGES_ALL(RONNY_X_NAME)
#undef RONNY_X_NAME
};

const char *ronny_message_name(ronny_msg_id id)
{
    return (unsigned)id < RONNY_MSG_COUNT ? message_names[id] : "?";
}

const char *ronny_error_name(ronny_error_kind kind)
{
    switch (kind) {
    case RONNY_ERROR_UNKNOWN_HEADER:
        return "unknown_header";
    case RONNY_ERROR_INVALID_PAYLOAD:
        return "invalid_payload";
    case RONNY_ERROR_TRUNCATED:
        return "truncated";
    default:
        return "?";
    }
}

const char *ronny_ir_sensor_name(unsigned sensor)
{
    static const char *const names[RONNY_IR_COUNT] = {"left_rear", "left_front", "right_front",
                                                      "right_rear", "front"};
    return sensor < RONNY_IR_COUNT ? names[sensor] : "?";
}

const char *ronny_mission_phase_name(unsigned phase)
{
    static const char *const names[RONNY_MISSION_PHASE_COUNT] = {
#define RONNY_X_PHASE_NAME(ident, value, name) name,
        RONNY_MISSION_PHASES(RONNY_X_PHASE_NAME)
#undef RONNY_X_PHASE_NAME
    };
    return phase < RONNY_MISSION_PHASE_COUNT ? names[phase] : "?";
}

const char *ronny_calibration_status_name(unsigned status)
{
    static const char *const names[RONNY_CALIBRATION_STATUS_COUNT] = {
#define RONNY_X_CAL_STATUS_NAME(ident, value, name) name,
        RONNY_CALIBRATION_STATUSES(RONNY_X_CAL_STATUS_NAME)
#undef RONNY_X_CAL_STATUS_NAME
    };
    return status < RONNY_CALIBRATION_STATUS_COUNT ? names[status] : "?";
}

/* Field 0 is the block; the lists' fields are 1, 2, ... (ronny_table.c checks). */
const char *ronny_control_calibration_field_name(unsigned field)
{
    static const char *const names[RONNY_CONTROL_CAL_COUNT + 1u] = {
        "block",
#define RONNY_X_CAL_FIELD_NAME(ident, id, name) name,
        RONNY_CONTROL_CALIBRATION_FIELDS(RONNY_X_CAL_FIELD_NAME)
    };
    return field <= RONNY_CONTROL_CAL_COUNT ? names[field] : "?";
}

const char *ronny_sensor_calibration_field_name(unsigned field)
{
    static const char *const names[RONNY_SENSOR_CAL_COUNT + 1u] = {
        "block",
        RONNY_SENSOR_CALIBRATION_FIELDS(RONNY_X_CAL_FIELD_NAME)
#undef RONNY_X_CAL_FIELD_NAME
    };
    return field <= RONNY_SENSOR_CAL_COUNT ? names[field] : "?";
}
