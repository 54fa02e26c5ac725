/*
 * The Ronny wire protocol: one C99 library for the ground station, the tools
 * and the three ATmega1284P units. No heap, no stdio, no floating point.
 *
 * Everything here is generated from the message table in ronny_message_table.h.
 */
#ifndef RONNY_PROTOCOL_H
#define RONNY_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#include "protocol/ronny_message_table.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Modules and header bits ------------------------------------------ */

/* Module codes as they appear in the header's sender and receiver bits. */
typedef enum {
    RONNY_MODULE_CONTROL = 0,
    RONNY_MODULE_SENSOR = 1,
    RONNY_MODULE_COMM = 2,
    RONNY_MODULE_PC = 3
} ronny_module;

/* "control", "sensor", "comm", "pc"; "?" for a value outside 0..3. */
const char *ronny_module_name(unsigned module);

/* Header byte XXYYZZZZ: XX sender (bits 7-6), YY receiver (5-4), ZZZZ type. */
#define RONNY_HEADER(sender, receiver, type) \
    ((uint8_t)((((sender)&3u) << 6) | (((receiver)&3u) << 4) | ((type)&15u)))
#define RONNY_HEADER_SENDER(header) (((uint8_t)(header) >> 6) & 3u)
#define RONNY_HEADER_RECEIVER(header) (((uint8_t)(header) >> 4) & 3u)
#define RONNY_HEADER_TYPE(header) ((uint8_t)(header)&15u)

uint8_t ronny_header_make(ronny_module sender, ronny_module receiver, unsigned type);
ronny_module ronny_header_sender(uint8_t header);
ronny_module ronny_header_receiver(uint8_t header);
unsigned ronny_header_type(uint8_t header);

/* ---- The table ---------------------------------------------------------- */

typedef enum {
#define RONNY_X_PAYLOAD_ENUM(payload, bytes) RONNY_PAYLOAD_##payload,
    RONNY_PAYLOADS(RONNY_X_PAYLOAD_ENUM)
#undef RONNY_X_PAYLOAD_ENUM
        RONNY_PAYLOAD_COUNT
} ronny_payload;

typedef enum {
#define RONNY_X_ID_ENUM(ident, fn, header, name, from, to, payload, cast) RONNY_MSG_##ident,
    RONNY_MESSAGES_ALL(RONNY_X_ID_ENUM)
#undef RONNY_X_ID_ENUM
        RONNY_MSG_COUNT
} ronny_msg_id;

/* Header constants: RONNY_HDR_POSITION == 0x30, ... */
enum {
#define RONNY_X_HDR_ENUM(ident, fn, header, name, from, to, payload, cast) RONNY_HDR_##ident = header,
    RONNY_MESSAGES_ALL(RONNY_X_HDR_ENUM)
#undef RONNY_X_HDR_ENUM
        RONNY_HDR_UNUSED_ = 0
};

/* Total frame lengths (header included): RONNY_LEN_POSITION == 3, ... */
enum {
#define RONNY_X_PAYLOAD_LEN(payload, bytes) RONNY_PAYLOAD_LEN_##payload = bytes,
    RONNY_PAYLOADS(RONNY_X_PAYLOAD_LEN)
#undef RONNY_X_PAYLOAD_LEN
#define RONNY_X_LEN_ENUM(ident, fn, header, name, from, to, payload, cast) \
    RONNY_LEN_##ident = 1 + RONNY_PAYLOAD_LEN_##payload,
        RONNY_MESSAGES_ALL(RONNY_X_LEN_ENUM)
#undef RONNY_X_LEN_ENUM
            RONNY_LEN_UNUSED_ = 0
};

/* The longest frame of any message (0x40 and 0xB0). */
#define RONNY_MAX_FRAME 11u

/* Highest valid map coordinate: the map is 33 x 33 (indices 0..32). */
#define RONNY_MAP_MAX_COORDINATE 32u

typedef enum {
    RONNY_DIALECT_STANDARD = 0, /* the table of 2015 system section 2.2 */
    RONNY_DIALECT_2015 = 1      /* what the 2015 robot really sent (section 2.3) */
} ronny_dialect;

typedef enum { RONNY_CAST_DIRECT = 0, RONNY_CAST_BROADCAST = 1 } ronny_cast;

typedef struct {
    uint8_t header;
    uint8_t length; /* total, header included */
    uint8_t from;   /* ronny_module */
    uint8_t to;     /* ronny_module */
    uint8_t payload;/* ronny_payload */
    uint8_t cast;   /* ronny_cast */
} ronny_message_info;

/* Table row of a message id; NULL for an id out of range. */
const ronny_message_info *ronny_info(ronny_msg_id id);

/* The JSON / display name of a message id ("position"); "?" when out of range.
 * Lives in its own object file so firmware that never names messages does not
 * link the strings. */
const char *ronny_message_name(ronny_msg_id id);

/* The path a message really travels: its sender and receiver, which are the
 * FROM/TO columns except for the rows of RONNY_ROUTE_EXCEPTIONS. Returns 0
 * (and leaves the outputs alone) for an id out of range. */
int ronny_route(ronny_msg_id id, ronny_module *sender, ronny_module *receiver);

/* Message id of a header in a dialect; RONNY_MSG_COUNT when not a known header. */
ronny_msg_id ronny_lookup(ronny_dialect dialect, uint8_t header);

/* Total frame length of a header in a dialect; 0 when not a known header. */
uint8_t ronny_frame_length(ronny_dialect dialect, uint8_t header);

/* ---- Messages ------------------------------------------------------------- */

/* Order of the five IR distances in 0x40 / 0xB0. */
typedef enum {
    RONNY_IR_LEFT_REAR = 0,
    RONNY_IR_LEFT_FRONT = 1,
    RONNY_IR_RIGHT_FRONT = 2,
    RONNY_IR_RIGHT_REAR = 3,
    RONNY_IR_FRONT = 4,
    RONNY_IR_COUNT = 5
} ronny_ir_sensor;

/* "left_rear", "left_front", "right_front", "right_rear", "front" (JSON keys). */
const char *ronny_ir_sensor_name(unsigned sensor);

/* One step of the KP/KD bytes (0xC7, 0xC8, 0x36): byte 100 is gain 3200. */
#define RONNY_GAIN_UNIT 32

/* Values of play_sound (0xD1): a tune (the comm unit has RONNY_SOUND_TUNE_COUNT
 * slots; the mission uses the siren and the fanfare), or stop. */
#define RONNY_SOUND_TUNE_COUNT 10u
#define RONNY_SOUND_TUNE_READY 0u
#define RONNY_SOUND_TUNE_SIREN 1u
#define RONNY_SOUND_TUNE_FANFARE 2u
#define RONNY_SOUND_STOP 11u

/* Phases of mission_phase (0x37): RONNY_PHASE_IDLE == 0, ... in the order
 * of RONNY_MISSION_PHASES; RONNY_MISSION_PHASE_COUNT is one past the last. */
typedef enum {
#define RONNY_X_PHASE_ENUM(ident, value, name) RONNY_PHASE_##ident = value,
    RONNY_MISSION_PHASES(RONNY_X_PHASE_ENUM)
#undef RONNY_X_PHASE_ENUM
        RONNY_PHASE_UNUSED_ = -1
} ronny_mission_phase;

enum {
#define RONNY_X_PHASE_SLOT(ident, value, name) RONNY_PHASE_SLOT_##ident,
    RONNY_MISSION_PHASES(RONNY_X_PHASE_SLOT)
#undef RONNY_X_PHASE_SLOT
        RONNY_MISSION_PHASE_COUNT
};

/* The JSON / log name of a phase ("search"); "?" when out of range. */
const char *ronny_mission_phase_name(unsigned phase);

/* Statuses of the calibration read-backs (0x39, 0x71): RONNY_CALIBRATION_OK
 * == 0, ... in the order of RONNY_CALIBRATION_STATUSES. */
typedef enum {
#define RONNY_X_CAL_STATUS_ENUM(ident, value, name) RONNY_CALIBRATION_##ident = value,
    RONNY_CALIBRATION_STATUSES(RONNY_X_CAL_STATUS_ENUM)
#undef RONNY_X_CAL_STATUS_ENUM
        RONNY_CALIBRATION_STATUS_COUNT
} ronny_calibration_status;

/* The field bytes of each unit's calibration (RONNY_CONTROL_CAL_<IDENT>,
 * RONNY_SENSOR_CAL_<IDENT>); *_COUNT is the number of fields, which is
 * also the highest field byte (0 is the block). */
typedef enum {
#define RONNY_X_CONTROL_CAL_ENUM(ident, id, name) RONNY_CONTROL_CAL_##ident = id,
    RONNY_CONTROL_CALIBRATION_FIELDS(RONNY_X_CONTROL_CAL_ENUM)
#undef RONNY_X_CONTROL_CAL_ENUM
        RONNY_CONTROL_CAL_END_
} ronny_control_calibration_field;
#define RONNY_CONTROL_CAL_COUNT ((unsigned)RONNY_CONTROL_CAL_END_ - 1u)

typedef enum {
#define RONNY_X_SENSOR_CAL_ENUM(ident, id, name) RONNY_SENSOR_CAL_##ident = id,
    RONNY_SENSOR_CALIBRATION_FIELDS(RONNY_X_SENSOR_CAL_ENUM)
#undef RONNY_X_SENSOR_CAL_ENUM
        RONNY_SENSOR_CAL_END_
} ronny_sensor_calibration_field;
#define RONNY_SENSOR_CAL_COUNT ((unsigned)RONNY_SENSOR_CAL_END_ - 1u)

/* Names for JSON and people: "ok", "rotation_units_per_degree", "block"
 * for field 0; "?" when out of range. */
const char *ronny_calibration_status_name(unsigned status);
const char *ronny_control_calibration_field_name(unsigned field);
const char *ronny_sensor_calibration_field_name(unsigned field);

/* Distance values outside a sensor's range. */
#define RONNY_IR_BELOW_RANGE 0u
#define RONNY_IR_ABOVE_RANGE 65535u
/* The farthest distance a sensor reports: the first entry of its model's
 * table (the sides' GP2Y0A21 at ADC 190, the front's GP2Y0A02YK at ADC
 * 140; a test of the sensor core checks the generated tables against these).
 * A reading above it that is not RONNY_IR_ABOVE_RANGE is no distance. */
#define RONNY_IR_SIDE_FARTHEST_MM 304u
#define RONNY_IR_FRONT_FARTHEST_MM 891u

/* A decoded message: its id plus the fields of its payload shape. */
typedef struct {
    uint8_t id; /* ronny_msg_id */
    union {
        struct {
            uint8_t x, y;
        } coordinates; /* COORDINATES */
        uint16_t distances_mm[RONNY_IR_COUNT]; /* DISTANCES */
        struct {
            int8_t distance_mm;
            int8_t rotation_deg; /* always 0 for DISTANCE_ONLY */
        } odometry; /* ODOMETRY, DISTANCE_ONLY */
        uint8_t value;        /* BYTE */
        int8_t signed_value;  /* SIGNED_BYTE */
        uint8_t bus_header;   /* BUS_ERROR */
        struct {
            uint8_t kp_byte; /* KP in units of 32 */
            uint8_t kd_byte; /* KD in units of 32 */
            int8_t trim;
        } regulator; /* REGULATOR */
        struct {
            uint16_t arbitration_lost; /* bus tries lost to another master */
            uint16_t retries;          /* bus tries repeated after a loss or NACK */
            uint16_t dropped_frames;   /* frames lost on the way, any cause */
            uint16_t uart_overruns;    /* bytes from the PC lost before use */
        } bus_health; /* BUS_HEALTH */
        struct {
            uint8_t phase; /* ronny_mission_phase */
            uint8_t x, y;  /* the square the robot is in */
        } mission_phase; /* MISSION_PHASE */
        struct {
            uint8_t field; /* RONNY_*_CAL_*, or 0: the whole block */
            int16_t value;
        } calibration_write; /* CALIBRATION_WRITE */
        struct {
            uint8_t status;  /* ronny_calibration_status */
            uint8_t version; /* the block's layout version as stored (0xFF: blank) */
            uint8_t field;   /* RONNY_*_CAL_*, or 0: the block (value: field count) */
            int16_t value;   /* the value in use */
        } calibration; /* CALIBRATION */
    } u;
} ronny_message;

/* 1 when the message's fields are in range (a map coordinate at most 32,
 * a mission phase below RONNY_MISSION_PHASE_COUNT, a calibration status
 * below RONNY_CALIBRATION_STATUS_COUNT). */
int ronny_message_valid(const ronny_message *message);

/* Writes the frame of a message into buf. Returns the frame length, or 0 when
 * the id is unknown, a field is out of range or cap is too small. */
size_t ronny_pack(const ronny_message *message, uint8_t *buf, size_t cap);

/* Parses one complete frame (frame[0] is the header) in a dialect.
 * Returns 1 on success; 0 for an unknown header, a wrong length or an
 * out-of-range payload. */
int ronny_unpack(ronny_dialect dialect, const uint8_t *frame, size_t length, ronny_message *out);

/* One pack function per message, generated from the table:
 *   size_t ronny_pack_position(uint8_t *buf, size_t cap, uint8_t x, uint8_t y);
 *   size_t ronny_pack_drive_forward(uint8_t *buf, size_t cap);
 *   size_t ronny_pack_sensor_readings(uint8_t *buf, size_t cap, const uint16_t mm[5]);
 *   ...
 * The parameters follow the payload shape (RONNY_PARAMS_<PAYLOAD> below). */
#define RONNY_PARAMS_NONE
#define RONNY_PARAMS_COORDINATES , uint8_t x, uint8_t y
#define RONNY_PARAMS_DISTANCES , const uint16_t distances_mm[RONNY_IR_COUNT]
#define RONNY_PARAMS_ODOMETRY , int8_t distance_mm, int8_t rotation_deg
#define RONNY_PARAMS_DISTANCE_ONLY , int8_t distance_mm
#define RONNY_PARAMS_BYTE , uint8_t value
#define RONNY_PARAMS_SIGNED_BYTE , int8_t value
#define RONNY_PARAMS_BUS_ERROR , uint8_t bus_header
#define RONNY_PARAMS_REGULATOR , uint8_t kp_byte, uint8_t kd_byte, int8_t trim
#define RONNY_PARAMS_BUS_HEALTH                                                           \
    , uint16_t arbitration_lost, uint16_t retries, uint16_t dropped_frames, \
        uint16_t uart_overruns
#define RONNY_PARAMS_MISSION_PHASE , uint8_t phase, uint8_t x, uint8_t y
#define RONNY_PARAMS_CALIBRATION_WRITE , uint8_t field, int16_t value
#define RONNY_PARAMS_CALIBRATION , uint8_t status, uint8_t version, uint8_t field, int16_t value

#define RONNY_X_PACK_DECL(ident, fn, header, name, from, to, payload, cast) \
    size_t ronny_pack_##fn(uint8_t *buf, size_t cap RONNY_PARAMS_##payload);
RONNY_MESSAGES_ALL(RONNY_X_PACK_DECL)
#undef RONNY_X_PACK_DECL

/* ---- Streaming decoder ----------------------------------------------------- */

/* Stream offsets and counts of the decoder. 64 bits by default, so a
 * recording or a link that runs for weeks never wraps. A build for a chip
 * that never sees 4 GiB may choose 16 or 32 bits (the AVR build chooses 16);
 * the counts then wrap modulo 2^bits. */
#ifndef RONNY_STREAM_COUNT_BITS
#define RONNY_STREAM_COUNT_BITS 64
#endif
#if RONNY_STREAM_COUNT_BITS == 64
typedef uint64_t ronny_stream_count;
#elif RONNY_STREAM_COUNT_BITS == 32
typedef uint32_t ronny_stream_count;
#elif RONNY_STREAM_COUNT_BITS == 16
typedef uint16_t ronny_stream_count;
#else
#error "RONNY_STREAM_COUNT_BITS must be 16, 32 or 64"
#endif

typedef enum {
    RONNY_ERROR_UNKNOWN_HEADER = 0, /* byte skipped */
    RONNY_ERROR_INVALID_PAYLOAD = 1, /* complete frame out of range; resumes after its header */
    RONNY_ERROR_TRUNCATED = 2,       /* frame still incomplete at the end of input */
    RONNY_ERROR_KIND_COUNT = 3
} ronny_error_kind;

/* "unknown_header", "invalid_payload", "truncated". */
const char *ronny_error_name(ronny_error_kind kind);

typedef enum { RONNY_EVENT_MESSAGE = 0, RONNY_EVENT_ERROR = 1 } ronny_event_kind;

typedef struct {
    uint8_t kind;   /* ronny_event_kind */
    uint8_t error;  /* ronny_error_kind, for RONNY_EVENT_ERROR */
    uint8_t header; /* the header byte (also for errors) */
    uint8_t length; /* bytes in frame: the whole frame for a message or an
                       invalid payload, what arrived for truncated, 1 for unknown */
    ronny_stream_count offset; /* stream offset of the header byte */
    const uint8_t *frame; /* the raw bytes; valid only during the callback */
    ronny_message message; /* for RONNY_EVENT_MESSAGE */
} ronny_event;

typedef void (*ronny_event_fn)(void *context, const ronny_event *event);

typedef struct {
    ronny_stream_count messages;
    ronny_stream_count errors[RONNY_ERROR_KIND_COUNT];
    ronny_stream_count bytes; /* bytes fed */
} ronny_decoder_counters;

/* The header/byte state machine. Opaque in spirit: use the functions. */
typedef struct {
    uint8_t dialect;
    uint8_t frame_length;   /* bytes of the current frame held in frame[] */
    uint8_t frame_expected; /* total length of the current frame; 0 = idle */
    uint8_t frame[RONNY_MAX_FRAME];
    ronny_stream_count frame_offset; /* stream offset of frame[0] */
    ronny_stream_count first_offset; /* stream offset of the first byte fed; the
                                        next byte's is first_offset + counters.bytes */
    ronny_decoder_counters counters;
} ronny_decoder;

void ronny_decoder_init(ronny_decoder *decoder, ronny_dialect dialect);

/* The same for a stream picked up part-way: the first byte fed has stream
 * offset first_offset (the events' offsets count from there; the counters
 * still count only what this decoder is fed). */
void ronny_decoder_init_at(ronny_decoder *decoder, ronny_dialect dialect,
                           ronny_stream_count first_offset);

/* Feeds bytes; calls emit for every message and error, in stream order.
 * Splitting a stream into any chunks gives the same events. */
void ronny_decoder_feed(ronny_decoder *decoder, const uint8_t *data, size_t length,
                        ronny_event_fn emit, void *context);

/* The part of ronny_decoder_feed_byte that is not inline: a byte that begins
 * or completes a frame (or is an unknown header). Only that function calls
 * it; a byte inside a frame passed here directly would end the frame. */
void ronny_decoder_feed_edge_byte(ronny_decoder *decoder, uint8_t byte, ronny_event_fn emit,
                                  void *context);

/* One byte. Inline only for a byte inside a frame that does not complete
 * it (one compare, the byte's store and two counts), which is most bytes of
 * a stream: such a byte then costs no call. (The callback is not named
 * `emit` here: Qt defines that word as a macro.) */
static inline void ronny_decoder_feed_byte(ronny_decoder *decoder, uint8_t byte,
                                           ronny_event_fn on_event, void *context)
{
    const uint8_t held = decoder->frame_length;
    if ((uint8_t)(held + 1u) < decoder->frame_expected) {
        decoder->frame[held] = byte;
        decoder->frame_length = (uint8_t)(held + 1u);
        decoder->counters.bytes++;
        return;
    }
    ronny_decoder_feed_edge_byte(decoder, byte, on_event, context);
}

/* End of input: reports a frame still incomplete as truncated, then resets to
 * idle (offsets and counters keep counting). */
void ronny_decoder_finish(ronny_decoder *decoder, ronny_event_fn emit, void *context);

/* 1 while a frame has begun but is not complete. */
int ronny_decoder_in_frame(const ronny_decoder *decoder);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_PROTOCOL_H */
