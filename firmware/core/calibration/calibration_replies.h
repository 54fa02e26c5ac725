/*
 * The read-backs of a calibration block (0x39 from the control unit, 0x71
 * from the sensor unit): status, the version byte found in the EEPROM, the
 * field and its value in use. Field 0 is the block itself, with the number
 * of fields as its value.
 *
 * A reply the bus driver refuses (its queue full) stays pending and goes
 * with the next calibration_send_pending, which the unit calls from its
 * regular work; a request for the whole block queues every field and they
 * go out as fast as the bus takes them.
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

/* Sends pending read-backs (with the block's status) until none is left or
 * the bus refuses one. */
uint8_t calibration_send_pending(calibration_block *block, const calibration_output *out);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_REPLIES_H */
