/*
 * The decoder's plain path: the header/byte state machine one byte at a
 * time, through ronny_frame_length and ronny_unpack, exactly as the rules of
 * docs/protocol.md read. The fast paths of ronny_decoder.c hand it what is
 * rare (a frame split across calls, the bytes of an invalid frame scanned
 * again) and must otherwise give the very same events: the differential
 * test (tests/protocol) and the decoder fuzzer feed both and compare every
 * event, offset and counter. Not for applications: use ronny_decoder_feed.
 */
#ifndef RONNY_DECODER_PLAIN_H
#define RONNY_DECODER_PLAIN_H

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ronny_decoder_feed by the plain path alone: same state, same events. The
 * two may be mixed on one decoder. */
void ronny_decoder_feed_plain(ronny_decoder *decoder, const uint8_t *data, size_t length,
                              ronny_event_fn emit, void *context);

/* ---- Shared with ronny_decoder.c */

/* One byte at stream offset `offset` through the state machine (the byte
 * counter is the caller's). */
void ronny_decoder_plain_byte(ronny_decoder *decoder, uint8_t byte, ronny_stream_count offset,
                              ronny_event_fn emit, void *context);

/* Rule 2 after an invalid frame at `offset`: its bytes after the header go
 * through the state machine again. */
void ronny_decoder_plain_rescan(ronny_decoder *decoder, const uint8_t *frame, uint8_t length,
                                ronny_stream_count offset, ronny_event_fn emit, void *context);

/* Counts and reports an error event. */
void ronny_decoder_emit_error(ronny_decoder *decoder, ronny_error_kind kind,
                              ronny_stream_count offset, const uint8_t *bytes, uint8_t length,
                              ronny_event_fn emit, void *context);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_DECODER_PLAIN_H */
