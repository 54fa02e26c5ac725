/*
 * The chip's EEPROM for the calibration block (core/calibration): reads
 * and writes through avr-libc, which runs the EEMPE/EEPE sequence with the
 * interrupts held off for those four cycles, as the datasheet asks. A write
 * waits for the previous one (about 3.3 ms each) and skips a byte that is
 * already stored, so rewriting a block costs only its changed bytes.
 */
#ifndef RONNY_AVR_EEPROM_H
#define RONNY_AVR_EEPROM_H

#include "core/calibration/calibration_eeprom.h"

/* The port to hand to control_attach_eeprom / sensor_unit_attach_eeprom. */
extern const calibration_eeprom avr_eeprom;

#endif /* RONNY_AVR_EEPROM_H */
