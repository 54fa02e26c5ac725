/*
 * Maps the flash-table hooks of the protocol library and the cores
 * (app/protocol/ronny_flash.h) to avr-libc: tables go to program memory and
 * are read with LPM. The AVR build passes
 * RONNY_FLASH_HEADER="avr/common/avr_flash.h" to every protocol and core file.
 */
#ifndef RONNY_AVR_FLASH_H
#define RONNY_AVR_FLASH_H

#include <avr/pgmspace.h>

#define RONNY_FLASH_STORAGE PROGMEM
#define ronny_flash_read_u8(address) pgm_read_byte(address)
#define ronny_flash_read_u16(address) pgm_read_word(address)

#endif /* RONNY_AVR_FLASH_H */
