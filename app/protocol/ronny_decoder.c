/*
 * The header/byte state machine.
 *
 * There is no start marker or checksum on the wire, so the header byte alone
 * says how many bytes follow. The decoder is idle until a known header
 * arrives, then collects exactly that frame. The three resynchronisation rules
 * (docs/protocol.md):
 *   1. an unknown header byte is reported and skipped;
 *   2. a complete frame with an out-of-range payload is reported at its header
 *      offset and decoding resumes at the byte right after that header, so the
 *      payload bytes are scanned again as possible headers (they are kept in
 *      replay[] for that);
 *   3. a frame still incomplete at the end of input is reported as truncated.
 *
 * Bytes fed are processed strictly in stream order; a chunk boundary never
 * changes the outcome, because all state between bytes lives in the struct.
 */
#include <string.h>

#include "ronny_protocol.h"

typedef struct {
    ronny_event_fn emit;
    void *context;
} sink;

void ronny_decoder_init(ronny_decoder *decoder, ronny_dialect dialect)
{
    memset(decoder, 0, sizeof *decoder);
    decoder->dialect = (uint8_t)dialect;
}

int ronny_decoder_in_frame(const ronny_decoder *decoder)
{
    return decoder->frame_expected != 0;
}

static void emit_error(ronny_decoder *d, const sink *out, ronny_error_kind kind, uint32_t offset,
                       const uint8_t *bytes, uint8_t length)
{
    ronny_event event;
    memset(&event, 0, sizeof event);
    event.kind = RONNY_EVENT_ERROR;
    event.error = (uint8_t)kind;
    event.header = bytes[0];
    event.length = length;
    event.offset = offset;
    event.frame = bytes;
    d->counters.errors[kind]++;
    if (out->emit)
        out->emit(out->context, &event);
}

/* A complete frame: a message, or an invalid payload (returns 0). */
static int complete_frame(ronny_decoder *d, const sink *out, const uint8_t *frame,
                          uint8_t length, uint32_t offset)
{
    ronny_event event;
    if (!ronny_unpack((ronny_dialect)d->dialect, frame, length, &event.message)) {
        emit_error(d, out, RONNY_ERROR_INVALID_PAYLOAD, offset, frame, length);
        return 0;
    }
    event.kind = RONNY_EVENT_MESSAGE;
    event.error = 0;
    event.header = frame[0];
    event.length = length;
    event.offset = offset;
    event.frame = frame;
    d->counters.messages++;
    if (out->emit)
        out->emit(out->context, &event);
    return 1;
}

static void process_byte(ronny_decoder *d, const sink *out, uint8_t byte, uint32_t offset);

/* Rule 2: scan the invalid frame's payload bytes again. They may hold the
 * start of a frame that continues in bytes not yet fed; process_byte keeps
 * such a frame in frame[] as usual. */
static void replay_after_invalid(ronny_decoder *d, const sink *out, const uint8_t *frame,
                                 uint8_t length, uint32_t offset)
{
    uint8_t copy[RONNY_MAX_FRAME];
    uint8_t i;
    memcpy(copy, frame, length);
    for (i = 1; i < length; ++i)
        process_byte(d, out, copy[i], offset + i);
}

static void process_byte(ronny_decoder *d, const sink *out, uint8_t byte, uint32_t offset)
{
    if (d->frame_expected == 0) {
        uint8_t length = ronny_frame_length((ronny_dialect)d->dialect, byte);
        if (length == 0) {
            emit_error(d, out, RONNY_ERROR_UNKNOWN_HEADER, offset, &byte, 1);
            return;
        }
        d->frame_offset = offset;
        d->frame[0] = byte;
        d->frame_length = 1;
        d->frame_expected = length;
    } else {
        d->frame[d->frame_length++] = byte;
    }
    if (d->frame_length == d->frame_expected) {
        uint8_t length = d->frame_length;
        uint32_t frame_offset = d->frame_offset;
        d->frame_expected = 0;
        d->frame_length = 0;
        if (!complete_frame(d, out, d->frame, length, frame_offset))
            replay_after_invalid(d, out, d->frame, length, frame_offset);
    }
}

/* The fast path: idle, and the whole frame is inside the caller's buffer.
 * Returns the bytes consumed, 0 when the slow path must take the byte. */
static size_t try_whole_frame(ronny_decoder *d, const sink *out, const uint8_t *data,
                              size_t available, uint32_t offset)
{
    uint8_t length = ronny_frame_length((ronny_dialect)d->dialect, data[0]);
    if (length == 0 || length > available)
        return 0;
    if (!complete_frame(d, out, data, length, offset))
        return 1; /* rule 2: resume right after the header */
    return length;
}

void ronny_decoder_feed(ronny_decoder *decoder, const uint8_t *data, size_t length,
                        ronny_event_fn emit, void *context)
{
    sink out;
    size_t i = 0;
    out.emit = emit;
    out.context = context;
    decoder->counters.bytes += (uint32_t)length;
    while (i < length) {
        size_t used = 0;
        if (decoder->frame_expected == 0)
            used = try_whole_frame(decoder, &out, data + i, length - i, decoder->next_offset);
        if (used == 0) {
            process_byte(decoder, &out, data[i], decoder->next_offset);
            used = 1;
        }
        i += used;
        decoder->next_offset += (uint32_t)used;
    }
}

void ronny_decoder_feed_byte(ronny_decoder *decoder, uint8_t byte, ronny_event_fn emit,
                             void *context)
{
    ronny_decoder_feed(decoder, &byte, 1, emit, context);
}

void ronny_decoder_finish(ronny_decoder *decoder, ronny_event_fn emit, void *context)
{
    sink out;
    out.emit = emit;
    out.context = context;
    if (decoder->frame_expected != 0) {
        uint8_t length = decoder->frame_length;
        decoder->frame_expected = 0;
        decoder->frame_length = 0;
        emit_error(decoder, &out, RONNY_ERROR_TRUNCATED, decoder->frame_offset, decoder->frame,
                   length);
    }
}
