/*
 * A unit's calibration block in its EEPROM: the values the firmware would
 * otherwise take from compile-time constants, stored so a robot can be
 * brought up without a reflash (docs/bring-up.md). The control and the
 * sensor unit each keep one, with their own fields (the lists
 * RONNY_CONTROL_CALIBRATION_FIELDS and RONNY_SENSOR_CALIBRATION_FIELDS of
 * app/protocol/ronny_message_table.h; defaults and ranges in
 * core/control/control_calibration.c and core/sensor/sensor_calibration.c).
 *
 * Layout from EEPROM address CALIBRATION_BLOCK_ADDRESS (docs/firmware.md):
 *
 *   0        version, CALIBRATION_BLOCK_VERSION
 *   1        n, the number of fields
 *   2..2n+1  the values of fields 1..n, int16 big-endian
 *   2n+2     CRC-16/CCITT-FALSE of bytes 0..2n+1 (calibration_crc.h),
 *            big-endian
 *
 * Loading: all bytes 0xFF is a blank (erased) EEPROM; another version is
 * unknown; a wrong CRC, or more fields than the firmware knows (or none), is
 * damaged. A block of fewer fields is one an older firmware wrote (fields
 * are only ever added at the end): it is valid, the newer fields at their
 * defaults. In those three cases the
 * unit runs on its defaults (exactly the compile-time values) and says so
 * (the status of every read-back, and one read-back of the block at power-
 * on). Writing a field writes the whole block (the values in use with the
 * one changed) and reads it back: what the reply then reports is what the
 * EEPROM holds.
 */
#ifndef RONNY_CALIBRATION_BLOCK_H
#define RONNY_CALIBRATION_BLOCK_H

#include <stddef.h>
#include <stdint.h>

#include "core/calibration/calibration_eeprom.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CALIBRATION_BLOCK_VERSION 1u
#define CALIBRATION_BLOCK_ADDRESS 0u
/* The most fields a unit has (the sensor unit's 15, with room; the pending
 * read-backs are bits of 32). */
#define CALIBRATION_MAX_FIELDS 16u
/* Bytes of a block of n fields: version, count, values, CRC. */
#define CALIBRATION_BLOCK_BYTES(n) (2u + 2u * (n) + 2u)

/* The accepted values of a field (both included). */
typedef struct {
    int16_t low;
    int16_t high;
} calibration_range;

/* What a unit's block holds: its field count, defaults and ranges (field f
 * at index f - 1), and the pack function of its read-back message. */
typedef struct {
    uint8_t count;
    const int16_t *defaults;
    const calibration_range *ranges;
    size_t (*pack_reply)(uint8_t *buf, size_t cap, uint8_t status, uint8_t version, uint8_t field,
                         int16_t value);
} calibration_layout;

typedef struct {
    const calibration_layout *layout;
    calibration_eeprom eeprom;
    int16_t values[CALIBRATION_MAX_FIELDS]; /* in use: stored, or the defaults */
    uint8_t status;  /* ronny_calibration_status of the last load */
    uint8_t version; /* the version byte found in the EEPROM */
    uint32_t pending; /* read-backs still to send: bit f for field f */
} calibration_block;

/* The defaults, no EEPROM (status blank, nothing pending). */
void calibration_init(calibration_block *block, const calibration_layout *layout);

/* Takes the EEPROM (copied) and loads the block from it. When the block is
 * not valid, the read-back of the block (field 0) becomes pending: the
 * unit says it runs on its defaults. */
void calibration_attach(calibration_block *block, const calibration_eeprom *eeprom);

/* Reads the EEPROM into values (or the defaults), status and version. */
void calibration_load(calibration_block *block);

/* Writes a field (1..count) with a value in its range, or field 0 with
 * value 0 (the whole block back to the defaults), then loads the block
 * again. Returns the status for the reply: RONNY_CALIBRATION_REJECTED
 * (nothing written) for an unknown field or a value out of range,
 * RONNY_CALIBRATION_WRITE_FAILED when the EEPROM does not read back valid
 * with the value, otherwise the status of the new load (ok). */
uint8_t calibration_write(calibration_block *block, uint8_t field, int16_t value);

/* The value in use of field 1..count; field 0 gives the count. */
int16_t calibration_value(const calibration_block *block, uint8_t field);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_BLOCK_H */
