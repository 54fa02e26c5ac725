/*
 * The streaming decoder's fast paths.
 *
 * The rules are those of the plain state machine (ronny_decoder_plain.c);
 * these paths take the common cases a shorter way and must give the very
 * same events, offsets and counters (the differential test and the decoder
 * fuzzer check it):
 *   - one table row per header byte and dialect (frame length, message id,
 *     payload shape) instead of a lookup, a table row and a validity check
 *     in three files;
 *   - ronny_decoder_feed reads every frame that lies whole inside the
 *     caller's buffer in place, without a copy, and steps to the next one by
 *     the length the payload's reader returns, a constant of each shape (the
 *     row's length, loaded from the header byte just loaded, would put two
 *     loads in a row on the path from one frame to the next); an invalid
 *     frame there resumes right after its header in the same buffer (rule 2
 *     needs no rescan). A frame cut by the buffer's end is kept in frame[] and
 *     finished from the next buffer with one copy;
 *   - ronny_decoder_feed_byte stores a byte inside a frame inline, in the
 *     caller (ronny_protocol.h); the first and the last byte of a frame come
 *     here, each on a path that saves no register and, for the first, sets
 *     up no stack frame (the rare cases are functions of their own).
 * The plain path keeps only the rescan of an invalid frame held in frame[].
 */
#include <string.h>

#include "protocol/ronny_decoder_plain.h"
#include "protocol/ronny_flash.h"
#include "protocol/ronny_payload_read.h"

/* ---- The header rows, generated from the message table ----------------- */

typedef struct {
    uint8_t length;  /* total frame length, header included; 0: not a header of the dialect */
    uint8_t id;      /* ronny_msg_id */
    uint8_t payload; /* ronny_payload */
    uint8_t spare;   /* keeps a row at 4 bytes */
} header_row;

/* A header listed twice in one dialect does not compile in ronny_table.c
 * (duplicate case), so each designated row below is written once. In flash
 * on the AVR; file-local, so the host reads it without indirection. */
#define RONNY_X_HEADER_ROW(ident, fn, header, name, from, to, payload, cast) \
    [header] = {RONNY_LEN_##ident, RONNY_MSG_##ident, RONNY_PAYLOAD_##payload, 0},
static const header_row header_rows[2][256] RONNY_FLASH_STORAGE = {
    [RONNY_DIALECT_STANDARD] = {RONNY_MESSAGES_COMMON(RONNY_X_HEADER_ROW)
                                    RONNY_MESSAGES_STANDARD(RONNY_X_HEADER_ROW)},
    [RONNY_DIALECT_2015] = {RONNY_MESSAGES_COMMON(RONNY_X_HEADER_ROW)
                                RONNY_MESSAGES_2015(RONNY_X_HEADER_ROW)},
};
#undef RONNY_X_HEADER_ROW

/* The rows of a dialect, as ronny_lookup reads a dialect value. */
static inline const header_row *rows_of(uint8_t dialect)
{
    return header_rows[dialect == RONNY_DIALECT_2015 ? 1 : 0];
}

static inline header_row row_of(const header_row *rows, uint8_t header)
{
    header_row row;
    row.length = ronny_flash_read_u8(&rows[header].length);
    row.id = ronny_flash_read_u8(&rows[header].id);
    row.payload = ronny_flash_read_u8(&rows[header].payload);
    row.spare = 0;
    return row;
}

/* ---- Events ---------------------------------------------------------------- */

/* For a decoder that is given no callback. */
static void ignore_event(void *context, const ronny_event *event)
{
    (void)context;
    (void)event;
}

static void init_message_event(ronny_event *event)
{
    event->kind = RONNY_EVENT_MESSAGE;
    event->error = 0;
}

/* A whole frame whose header row is `row`, read into *event (a message
 * event): reports it and returns its length, or returns 0 for an invalid
 * payload, which the caller reports. */
static inline unsigned emit_frame(ronny_decoder *d, ronny_event *event, header_row row,
                                  const uint8_t *frame, ronny_stream_count offset,
                                  ronny_event_fn emit, void *context)
{
    const unsigned length = ronny_read_payload(row.payload, frame + 1, &event->message);
    if (length == 0)
        return 0;
    event->message.id = row.id;
    event->header = frame[0];
    event->length = row.length;
    event->offset = offset;
    event->frame = frame;
    d->counters.messages++;
    emit(context, event);
    return length;
}

/* Not inline where a rare path would make the common one save registers
 * and set up a stack frame it does not need. */
#if defined(__GNUC__)
#define RONNY_NOT_INLINE __attribute__((noinline))
#else
#define RONNY_NOT_INLINE
#endif

/* The frame in frame[] was complete and invalid: its bytes after the header
 * are scanned again. */
static RONNY_NOT_INLINE void reject_held_frame(ronny_decoder *d, uint8_t length,
                                               ronny_event_fn emit, void *context)
{
    ronny_decoder_emit_error(d, RONNY_ERROR_INVALID_PAYLOAD, d->frame_offset, d->frame, length,
                             emit, context);
    ronny_decoder_plain_rescan(d, d->frame, length, d->frame_offset, emit, context);
}

/* The frame in frame[] is complete: a message, or an invalid frame. */
static void complete_held_frame(ronny_decoder *d, const header_row *rows, ronny_event_fn emit,
                                void *context)
{
    const header_row row = row_of(rows, d->frame[0]);
    ronny_event event;
    init_message_event(&event);
    d->frame_expected = 0;
    d->frame_length = 0;
    if (emit_frame(d, &event, row, d->frame, d->frame_offset, emit, context))
        return;
    reject_held_frame(d, row.length, emit, context);
}

/* Appends bytes of the current frame to frame[]: a few bytes, so a loop
 * rather than a call of memcpy. */
static void hold(ronny_decoder *d, const uint8_t *bytes, size_t count)
{
    size_t i;
    for (i = 0; i < count; ++i)
        d->frame[d->frame_length + i] = bytes[i];
    d->frame_length = (uint8_t)(d->frame_length + count);
}

/* The frame whose header is at `at` (stream offset `offset`), known to lie
 * whole in the buffer, or an unknown header: reports it and returns where
 * decoding goes on. */
static inline const uint8_t *decode_whole(ronny_decoder *d, ronny_event *event, header_row row,
                                          const uint8_t *at, ronny_stream_count offset,
                                          ronny_event_fn emit, void *context)
{
    unsigned taken;
    if (row.length == 0) {
        ronny_decoder_emit_error(d, RONNY_ERROR_UNKNOWN_HEADER, offset, at, 1, emit, context);
        return at + 1;
    }
    /* The length the payload's reader returns is a constant of its shape:
     * the next frame's address need not wait for the row's load. */
    taken = emit_frame(d, event, row, at, offset, emit, context);
    if (taken != 0)
        return at + taken;
    /* Rule 2: the bytes after the header are scanned again, and they are
     * right here. */
    ronny_decoder_emit_error(d, RONNY_ERROR_INVALID_PAYLOAD, offset, at, row.length, emit,
                             context);
    return at + 1;
}

/* ---- The decoder ------------------------------------------------------------ */

void ronny_decoder_init_at(ronny_decoder *decoder, ronny_dialect dialect,
                           ronny_stream_count first_offset)
{
    memset(decoder, 0, sizeof *decoder);
    decoder->dialect = (uint8_t)dialect;
    decoder->first_offset = first_offset;
}

void ronny_decoder_init(ronny_decoder *decoder, ronny_dialect dialect)
{
    ronny_decoder_init_at(decoder, dialect, 0);
}

int ronny_decoder_in_frame(const ronny_decoder *decoder)
{
    return decoder->frame_expected != 0;
}

void ronny_decoder_feed(ronny_decoder *decoder, const uint8_t *data, size_t length,
                        ronny_event_fn emit, void *context)
{
    /* Nothing to do, and `data` may be NULL (an empty buffer's): NULL + 0
     * below would be undefined behaviour in C. */
    if (length == 0)
        return;
    const header_row *const rows = rows_of(decoder->dialect);
    const uint8_t *at = data;
    const uint8_t *const end = data + length;
    /* The stream offset of `at` is this plus its address: one constant
     * instead of a second counter to carry through every frame. */
    const ronny_stream_count bias =
        (ronny_stream_count)(decoder->first_offset + decoder->counters.bytes -
                             (ronny_stream_count)(uintptr_t)data);
    ronny_event event;
#define OFFSET_OF(pointer) ((ronny_stream_count)(bias + (ronny_stream_count)(uintptr_t)(pointer)))
    if (!emit)
        emit = ignore_event;
    init_message_event(&event);
    decoder->counters.bytes += (ronny_stream_count)length;

    /* A frame begun earlier: its missing bytes in one copy. A rescan may
     * begin another one. */
    while (at < end && decoder->frame_expected != 0) {
        size_t take = (size_t)(decoder->frame_expected - decoder->frame_length);
        if (take > (size_t)(end - at))
            take = (size_t)(end - at);
        hold(decoder, at, take);
        at += take;
        if (decoder->frame_length == decoder->frame_expected)
            complete_held_frame(decoder, rows, emit, context);
    }

    /* A frame whose header lies before roomy_end lies whole in the buffer
     * (none is longer than RONNY_MAX_FRAME): this loop tests no length
     * against the bytes left. */
    if (length >= RONNY_MAX_FRAME) {
        const uint8_t *const roomy_end = end - (RONNY_MAX_FRAME - 1);
        while (at < roomy_end)
            at = decode_whole(decoder, &event, row_of(rows, *at), at, OFFSET_OF(at), emit,
                              context);
    }
    while (at < end) {
        const header_row row = row_of(rows, *at);
        if (row.length > (size_t)(end - at)) {
            /* Cut by the end of the buffer: held until the next one. */
            decoder->frame_offset = OFFSET_OF(at);
            decoder->frame_expected = row.length;
            hold(decoder, at, (size_t)(end - at));
            at = end;
        } else {
            at = decode_whole(decoder, &event, row, at, OFFSET_OF(at), emit, context);
        }
    }
#undef OFFSET_OF
}

/* An idle decoder's byte that is an unknown header or a whole message. */
static RONNY_NOT_INLINE void take_short_frame(ronny_decoder *d, header_row row,
                                              ronny_stream_count offset, ronny_event_fn emit,
                                              void *context)
{
    if (!emit)
        emit = ignore_event;
    if (row.length == 0) {
        ronny_decoder_emit_error(d, RONNY_ERROR_UNKNOWN_HEADER, offset, d->frame, 1, emit,
                                 context);
    } else {
        ronny_event event;
        init_message_event(&event);
        emit_frame(d, &event, row, d->frame, offset, emit, context);
    }
}

/* An idle decoder's byte: the first byte of a frame, or a short one. */
static void begin_frame(ronny_decoder *d, uint8_t byte, ronny_event_fn emit, void *context)
{
    const header_row row = row_of(rows_of(d->dialect), byte);
    const ronny_stream_count offset = (ronny_stream_count)(d->first_offset + d->counters.bytes);
    d->counters.bytes++;
    d->frame[0] = byte;
    if (row.length > 1) {
        d->frame_offset = offset;
        d->frame_length = 1;
        d->frame_expected = row.length;
        return;
    }
    take_short_frame(d, row, offset, emit, context);
}

void ronny_decoder_feed_edge_byte(ronny_decoder *decoder, uint8_t byte, ronny_event_fn emit,
                                  void *context)
{
    if (decoder->frame_expected == 0) {
        begin_frame(decoder, byte, emit, context);
        return;
    }
    decoder->counters.bytes++;
    decoder->frame[decoder->frame_length] = byte;
    complete_held_frame(decoder, rows_of(decoder->dialect), emit ? emit : ignore_event, context);
}

void ronny_decoder_finish(ronny_decoder *decoder, ronny_event_fn emit, void *context)
{
    if (decoder->frame_expected != 0) {
        uint8_t length = decoder->frame_length;
        decoder->frame_expected = 0;
        decoder->frame_length = 0;
        ronny_decoder_emit_error(decoder, RONNY_ERROR_TRUNCATED, decoder->frame_offset,
                                 decoder->frame, length, emit, context);
    }
}
