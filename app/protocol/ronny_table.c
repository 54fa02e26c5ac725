/* The message table as data, and header lookup per dialect. */
#include "protocol/ronny_protocol.h"

/* Compile-time checks of every row: the FROM/TO columns must say what the
 * header bits say, and no frame may be longer than RONNY_MAX_FRAME. */
#define RONNY_X_CHECK_ROW(ident, fn, header, name, from, to, payload, cast)                       \
    typedef char ronny_check_sender_##ident[RONNY_HEADER_SENDER(header) == RONNY_MODULE_##from \
                                                ? 1                                            \
                                                : -1];                                         \
    typedef char ronny_check_receiver_##ident[RONNY_HEADER_RECEIVER(header) == RONNY_MODULE_##to \
                                                  ? 1                                          \
                                                  : -1];                                       \
    typedef char ronny_check_length_##ident[RONNY_LEN_##ident <= RONNY_MAX_FRAME ? 1 : -1];
RONNY_MESSAGES_ALL(RONNY_X_CHECK_ROW)
#undef RONNY_X_CHECK_ROW

/* The phases' wire values are 0, 1, 2, ... in the order of the list, so
 * that "below RONNY_MISSION_PHASE_COUNT" is the validity rule and the names
 * are an array. */
#define RONNY_X_CHECK_PHASE(ident, value, name) \
    typedef char ronny_check_phase_##ident[(value) == RONNY_PHASE_SLOT_##ident ? 1 : -1];
RONNY_MISSION_PHASES(RONNY_X_CHECK_PHASE)
#undef RONNY_X_CHECK_PHASE

/* The same for the calibration statuses and for each unit's fields (1, 2,
 * ...: field 0 is the block), so "below the count" is the rule and the
 * names and the firmware's defaults are arrays. */
enum {
#define RONNY_X_CAL_STATUS_SLOT(ident, value, name) RONNY_CAL_STATUS_SLOT_##ident,
    RONNY_CALIBRATION_STATUSES(RONNY_X_CAL_STATUS_SLOT)
#undef RONNY_X_CAL_STATUS_SLOT
        RONNY_CAL_STATUS_SLOT_END_
};
#define RONNY_X_CHECK_CAL_STATUS(ident, value, name) \
    typedef char ronny_check_cal_status_##ident[(value) == RONNY_CAL_STATUS_SLOT_##ident ? 1 : -1];
RONNY_CALIBRATION_STATUSES(RONNY_X_CHECK_CAL_STATUS)
#undef RONNY_X_CHECK_CAL_STATUS

enum {
    RONNY_CONTROL_CAL_SLOT_BLOCK_,
#define RONNY_X_CAL_SLOT(ident, id, name) RONNY_CONTROL_CAL_SLOT_##ident,
    RONNY_CONTROL_CALIBRATION_FIELDS(RONNY_X_CAL_SLOT)
#undef RONNY_X_CAL_SLOT
};
#define RONNY_X_CHECK_CAL_FIELD(ident, id, name) \
    typedef char ronny_check_control_cal_##ident[(id) == RONNY_CONTROL_CAL_SLOT_##ident ? 1 : -1];
RONNY_CONTROL_CALIBRATION_FIELDS(RONNY_X_CHECK_CAL_FIELD)
#undef RONNY_X_CHECK_CAL_FIELD

enum {
    RONNY_SENSOR_CAL_SLOT_BLOCK_,
#define RONNY_X_CAL_SLOT(ident, id, name) RONNY_SENSOR_CAL_SLOT_##ident,
    RONNY_SENSOR_CALIBRATION_FIELDS(RONNY_X_CAL_SLOT)
#undef RONNY_X_CAL_SLOT
};
#define RONNY_X_CHECK_CAL_FIELD(ident, id, name) \
    typedef char ronny_check_sensor_cal_##ident[(id) == RONNY_SENSOR_CAL_SLOT_##ident ? 1 : -1];
RONNY_SENSOR_CALIBRATION_FIELDS(RONNY_X_CHECK_CAL_FIELD)
#undef RONNY_X_CHECK_CAL_FIELD

static const ronny_message_info table[RONNY_MSG_COUNT] = {
#define RONNY_X_INFO_ROW(ident, fn, header, name, from, to, payload, cast)                  \
    {header, RONNY_LEN_##ident, RONNY_MODULE_##from, RONNY_MODULE_##to, RONNY_PAYLOAD_##payload, \
     RONNY_CAST_##cast},
    RONNY_MESSAGES_ALL(RONNY_X_INFO_ROW)
#undef RONNY_X_INFO_ROW
};

const ronny_message_info *ronny_info(ronny_msg_id id)
{
    return (unsigned)id < RONNY_MSG_COUNT ? &table[id] : 0;
}

int ronny_route(ronny_msg_id id, ronny_module *sender, ronny_module *receiver)
{
    const ronny_message_info *info = ronny_info(id);
    if (!info)
        return 0;
    switch (id) {
#define RONNY_X_ROUTE_CASE(ident, real_sender, real_receiver) \
    case RONNY_MSG_##ident:                                   \
        *sender = RONNY_MODULE_##real_sender;                 \
        *receiver = RONNY_MODULE_##real_receiver;             \
        return 1;
        RONNY_ROUTE_EXCEPTIONS(RONNY_X_ROUTE_CASE)
#undef RONNY_X_ROUTE_CASE
    default:
        *sender = (ronny_module)info->from;
        *receiver = (ronny_module)info->to;
        return 1;
    }
}

/* A switch per dialect: in flash on the AVR, a jump table on the host.
 * Duplicate headers within one dialect do not compile (duplicate case). */
#define RONNY_X_LOOKUP_CASE(ident, fn, header, name, from, to, payload, cast) \
    case header:                                                          \
        return RONNY_MSG_##ident;

static ronny_msg_id lookup_standard(uint8_t header)
{
    switch (header) {
        RONNY_MESSAGES_COMMON(RONNY_X_LOOKUP_CASE)
        RONNY_MESSAGES_STANDARD(RONNY_X_LOOKUP_CASE)
    default:
        return RONNY_MSG_COUNT;
    }
}

static ronny_msg_id lookup_2015(uint8_t header)
{
    switch (header) {
        RONNY_MESSAGES_COMMON(RONNY_X_LOOKUP_CASE)
        RONNY_MESSAGES_2015(RONNY_X_LOOKUP_CASE)
    default:
        return RONNY_MSG_COUNT;
    }
}
#undef RONNY_X_LOOKUP_CASE

ronny_msg_id ronny_lookup(ronny_dialect dialect, uint8_t header)
{
    return dialect == RONNY_DIALECT_2015 ? lookup_2015(header) : lookup_standard(header);
}

uint8_t ronny_frame_length(ronny_dialect dialect, uint8_t header)
{
    ronny_msg_id id = ronny_lookup(dialect, header);
    return id == RONNY_MSG_COUNT ? 0 : table[id].length;
}
