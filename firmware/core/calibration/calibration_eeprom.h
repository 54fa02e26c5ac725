/*
 * The EEPROM as the firmware cores see it: one byte read or written at an
 * address. The hardware layer of a unit (firmware/avr/<unit>) implements it
 * with the chip's EEPROM (avr/common/avr_eeprom.c); the simulator and the
 * tests with bytes in memory. A write returns when the byte is stored (on
 * the chip about 3.3 ms; writing the byte that is already there costs
 * nothing there). A NULL read means "no EEPROM": every byte reads erased.
 */
#ifndef RONNY_CALIBRATION_EEPROM_H
#define RONNY_CALIBRATION_EEPROM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The ATmega1284P's EEPROM: 4 KiB, erased bytes read 0xFF. */
#define CALIBRATION_EEPROM_SIZE 4096u
#define CALIBRATION_EEPROM_ERASED 0xFFu

typedef struct {
    void *context;
    uint8_t (*read)(void *context, uint16_t address);
    void (*write)(void *context, uint16_t address, uint8_t value);
} calibration_eeprom;

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_EEPROM_H */
