/*
 * An EEPROM in memory for the simulated robot and the host tests: the
 * chip's 4 KiB, erased (0xFF) by calibration_memory_erase, kept as long as
 * the struct lives. Never used on the chip (firmware/avr has the real one).
 */
#ifndef RONNY_CALIBRATION_MEMORY_H
#define RONNY_CALIBRATION_MEMORY_H

#include <stdint.h>

#include "core/calibration/calibration_block.h"
#include "core/calibration/calibration_eeprom.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint8_t bytes[CALIBRATION_EEPROM_SIZE];
    uint32_t writes; /* bytes written (the same value again counts too) */
} calibration_memory;

/* Every byte 0xFF, no writes counted. */
void calibration_memory_erase(calibration_memory *memory);

/* The port for control_attach_eeprom / sensor_unit_attach_eeprom. */
calibration_eeprom calibration_memory_port(calibration_memory *memory);

/* Writes a valid block of the layout's defaults, as a robot holds it after
 * the PC wrote field 0. */
void calibration_memory_store_defaults(calibration_memory *memory, const calibration_layout *layout);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_MEMORY_H */
