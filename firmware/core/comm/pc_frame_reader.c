#include "core/comm/pc_frame_reader.h"

#include <string.h>

void pc_frame_reader_init(pc_frame_reader *reader)
{
    memset(reader, 0, sizeof *reader);
}

/* Frame length when header is one of the PC's own messages, else 0. The
 * route, not the bits, decides: 0xD1 has PC bits but only the control unit
 * may send it. */
static uint8_t pc_frame_length(uint8_t header)
{
    ronny_msg_id id = ronny_lookup(RONNY_DIALECT_STANDARD, header);
    const ronny_message_info *info = ronny_info(id);
    ronny_module sender;
    ronny_module receiver;
    if (info == 0 || !ronny_route(id, &sender, &receiver) || sender != RONNY_MODULE_PC) {
        return 0;
    }
    return info->length;
}

/* The drive command a terminal key stands for (2015), else the byte. */
static uint8_t header_of_key(uint8_t byte)
{
    switch (byte) {
    case 'w':
        return RONNY_HDR_DRIVE_FORWARD;
    case 'd':
        return RONNY_HDR_TURN_RIGHT;
    case 'a':
        return RONNY_HDR_TURN_LEFT;
    case 's':
        return RONNY_HDR_DRIVE_BACKWARD;
    case 'e':
        return RONNY_HDR_DRIVE_FORWARD_RIGHT;
    case 'q':
        return RONNY_HDR_DRIVE_FORWARD_LEFT;
    default:
        return byte;
    }
}

static void drop_partial(pc_frame_reader *reader)
{
    reader->counters.bytes_dropped += reader->length;
    reader->length = 0;
    reader->expected = 0;
}

/* The frame is complete: accept it if the protocol does. */
static int finish_frame(pc_frame_reader *reader)
{
    ronny_message message;
    int valid = ronny_unpack(RONNY_DIALECT_STANDARD, reader->frame, reader->length, &message);
    reader->expected = 0;
    if (!valid) {
        reader->counters.frames_invalid++;
        drop_partial(reader);
        return 0;
    }
    reader->counters.frames++;
    return 1;
}

int pc_frame_reader_byte(pc_frame_reader *reader, uint8_t byte, uint32_t now_ms)
{
    pc_frame_reader_expire(reader, now_ms);
    if (reader->expected == 0) {
        uint8_t length;
        byte = header_of_key(byte);
        length = pc_frame_length(byte);
        reader->length = 0;
        if (length == 0) {
            reader->counters.bytes_dropped++;
            return 0;
        }
        reader->expected = length;
        reader->started_ms = now_ms;
    }
    reader->frame[reader->length++] = byte;
    return reader->length == reader->expected ? finish_frame(reader) : 0;
}

void pc_frame_reader_expire(pc_frame_reader *reader, uint32_t now_ms)
{
    if (reader->expected != 0 &&
        (uint32_t)(now_ms - reader->started_ms) > PC_FRAME_TIMEOUT_MS) {
        reader->counters.frames_timed_out++;
        drop_partial(reader);
    }
}
