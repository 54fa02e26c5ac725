/*
 * One message on the I2C bus as the units hand it around: the 7-bit address
 * it goes to (or came in on) and the complete protocol frame, header first.
 *
 * The frame bytes are always built and read with the protocol library
 * (ronny_pack_*, ronny_unpack, RONNY_LEN_*); this struct only carries them.
 */
#ifndef RONNY_BUS_FRAME_H
#define RONNY_BUS_FRAME_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The longest frame the bus carries: the longest protocol frame. */
#define BUS_FRAME_MAX RONNY_MAX_FRAME

typedef struct {
    uint8_t address;              /* 7-bit I2C address, BUS_ADDRESS_* */
    uint8_t length;               /* bytes used in data[], 1..BUS_FRAME_MAX */
    uint8_t data[BUS_FRAME_MAX];  /* data[0] is the protocol header */
} bus_frame;

/*
 * How a unit core hands a frame to its bus driver (the TWI driver on the
 * chip, the simulated bus on the host). Returns 1 when the frame was taken
 * (queued for sending), 0 when it could not be (queue full, bad length).
 * The driver copies the bytes; frame need not outlive the call.
 */
typedef int (*bus_send_fn)(void *context, uint8_t address, const uint8_t *frame,
                           uint8_t length);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_BUS_FRAME_H */
