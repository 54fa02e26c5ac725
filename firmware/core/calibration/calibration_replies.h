/*
 * The read-backs of a calibration block (0x39 from the control unit, 0x71
 * from the sensor unit): status, the version byte found in the EEPROM, the
 * field and its value in use. Field 0 is the block itself, with the number
 * of fields as its value.
 *
 * A reply the bus driver refuses (its queue full) stays pending and goes
 * with a later calibration_send_pending, which the unit calls from its
 * regular work (the control unit every 2 ms tick, the sensor unit every
 * 40 ms sampling round). A request for the whole block queues every field,
 * and they go out one per call: all at once would flood the communication
 * unit, which relays both units' frames to the UART (on the emulated chips
 * a request to both units lost a frame in its receive ring).
 */
#ifndef RONNY_CALIBRATION_REPLIES_H
#define RONNY_CALIBRATION_REPLIES_H

#include <stdint.h>

#include "core/bus/bus_frame.h"
#include "core/calibration/calibration_block.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Where the replies go: the unit's bus driver. The functions below return
 * how many frames it refused (0 or 1), for the unit's own count. */
typedef struct {
    bus_send_fn bus_send;
    void *context;
} calibration_output;

/* Every field (0..count) pending, in field order. */
void calibration_request_all(calibration_block *block);

/* A write (calibration_write) and its reply: the written field's read-back
 * with the write's status; after field 0 (the defaults) every field
 * follows. */
uint8_t calibration_handle_write(calibration_block *block, uint8_t field, int16_t value,
                                 const calibration_output *out);

/* Sends the first pending read-back (with the block's status), if any. */
uint8_t calibration_send_pending(calibration_block *block, const calibration_output *out);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_REPLIES_H */
