/*
 * The header/byte state machine, one byte at a time (ronny_decoder_plain.h).
 *
 * There is no start marker or checksum on the wire, so the header byte alone
 * says how many bytes follow. The decoder is idle until a known header
 * arrives, then collects exactly that frame. The three resynchronisation rules
 * (docs/protocol.md):
 *   1. an unknown header byte is reported and skipped;
 *   2. a complete frame with an out-of-range payload is reported at its header
 *      offset and decoding resumes at the byte right after that header, so the
 *      payload bytes are scanned again as possible headers;
 *   3. a frame still incomplete at the end of input is reported as truncated
 *      (ronny_decoder_finish).
 *
 * Bytes are processed strictly in stream order, and all state between bytes
 * lives in the struct, so a chunk boundary never changes the outcome.
 */
#include <string.h>

#include "protocol/ronny_decoder_plain.h"

void ronny_decoder_emit_error(ronny_decoder *d, ronny_error_kind kind, ronny_stream_count offset,
                              const uint8_t *bytes, uint8_t length, ronny_event_fn emit,
                              void *context)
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
    if (emit)
        emit(context, &event);
}

/* A complete frame: a message, or an invalid payload (returns 0). */
static int complete_frame(ronny_decoder *d, const uint8_t *frame, uint8_t length,
                          ronny_stream_count offset, ronny_event_fn emit, void *context)
{
    ronny_event event;
    if (!ronny_unpack((ronny_dialect)d->dialect, frame, length, &event.message)) {
        ronny_decoder_emit_error(d, RONNY_ERROR_INVALID_PAYLOAD, offset, frame, length, emit,
                                 context);
        return 0;
    }
    event.kind = RONNY_EVENT_MESSAGE;
    event.error = 0;
    event.header = frame[0];
    event.length = length;
    event.offset = offset;
    event.frame = frame;
    d->counters.messages++;
    if (emit)
        emit(context, &event);
    return 1;
}

/* The payload bytes may hold the start of a frame that continues in bytes
 * not yet fed; the state machine keeps such a frame in frame[] as usual, so
 * the bytes are copied first. */
void ronny_decoder_plain_rescan(ronny_decoder *d, const uint8_t *frame, uint8_t length,
                                ronny_stream_count offset, ronny_event_fn emit, void *context)
{
    uint8_t copy[RONNY_MAX_FRAME];
    uint8_t i;
    memcpy(copy, frame, length);
    for (i = 1; i < length; ++i)
        ronny_decoder_plain_byte(d, copy[i], (ronny_stream_count)(offset + i), emit, context);
}

void ronny_decoder_plain_byte(ronny_decoder *d, uint8_t byte, ronny_stream_count offset,
                              ronny_event_fn emit, void *context)
{
    if (d->frame_expected == 0) {
        uint8_t length = ronny_frame_length((ronny_dialect)d->dialect, byte);
        if (length == 0) {
            ronny_decoder_emit_error(d, RONNY_ERROR_UNKNOWN_HEADER, offset, &byte, 1, emit,
                                     context);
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
        ronny_stream_count frame_offset = d->frame_offset;
        d->frame_expected = 0;
        d->frame_length = 0;
        if (!complete_frame(d, d->frame, length, frame_offset, emit, context))
            ronny_decoder_plain_rescan(d, d->frame, length, frame_offset, emit, context);
    }
}

void ronny_decoder_feed_plain(ronny_decoder *decoder, const uint8_t *data, size_t length,
                              ronny_event_fn emit, void *context)
{
    const ronny_stream_count offset =
        (ronny_stream_count)(decoder->first_offset + decoder->counters.bytes);
    size_t i;
    decoder->counters.bytes += (ronny_stream_count)length;
    for (i = 0; i < length; ++i)
        ronny_decoder_plain_byte(decoder, data[i], (ronny_stream_count)(offset + i), emit,
                                 context);
}
