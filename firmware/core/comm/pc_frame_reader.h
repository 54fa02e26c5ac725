/*
 * Cuts the byte stream from the PC into frames. Only the PC's own messages
 * are accepted (sender bits PC in the message table: drive commands,
 * KP/KD/trim, tape calibration); any other byte where a header is expected
 * is dropped and counted, and the next byte is tried as a header. A frame
 * whose data bytes stop coming is abandoned after PC_FRAME_TIMEOUT_MS, so a
 * lost byte cannot shift every later frame.
 *
 * As in 2015, the keys w d a s e q typed into a terminal are drive commands
 * too (0xC1..0xC6): only where a header is expected, never inside a frame,
 * so a KP/KD/trim byte of any value is data (2015 read 0xC1..0xC6 there as
 * a new header and lost the frame).
 */
#ifndef RONNY_PC_FRAME_READER_H
#define RONNY_PC_FRAME_READER_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The PC sends a frame's bytes back to back (115200 baud: 87 us a byte). */
#define PC_FRAME_TIMEOUT_MS 50u

typedef struct {
    uint32_t frames;          /* complete frames accepted */
    uint32_t bytes_dropped;   /* every byte dropped: no PC header, or part of a
                                 frame that timed out or was invalid */
    uint32_t frames_timed_out;/* frames abandoned incomplete */
    uint32_t frames_invalid;  /* complete frames the protocol rejected */
} pc_frame_reader_counters;

typedef struct {
    uint8_t frame[RONNY_MAX_FRAME];
    uint8_t length;   /* bytes in frame[] */
    uint8_t expected; /* total length of the frame being read; 0 = idle */
    uint32_t started_ms;
    pc_frame_reader_counters counters;
} pc_frame_reader;

void pc_frame_reader_init(pc_frame_reader *reader);

/* Feeds one byte. Returns 1 when it completed a valid frame: then
 * reader->frame holds it (reader->length bytes) until the next call. */
int pc_frame_reader_byte(pc_frame_reader *reader, uint8_t byte, uint32_t now_ms);

/* Abandons a frame begun more than PC_FRAME_TIMEOUT_MS before now_ms. */
void pc_frame_reader_expire(pc_frame_reader *reader, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_PC_FRAME_READER_H */
