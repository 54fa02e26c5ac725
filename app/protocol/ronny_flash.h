/*
 * Read-only tables that belong in program memory on the chip.
 *
 * The protocol library and the firmware cores stay free of AVR headers: a
 * build that wants their tables in flash defines RONNY_FLASH_HEADER to the
 * name of a header that provides
 *   RONNY_FLASH_STORAGE          the storage attribute (PROGMEM on the AVR)
 *   ronny_flash_read_u8(addr)    reads one uint8_t through such a pointer
 *   ronny_flash_read_u16(addr)   reads one uint16_t through such a pointer
 * (firmware/avr/common/avr_flash.h does). Without it, tables are ordinary
 * const arrays, which is what the host programs, the tests and the simulator
 * use.
 */
#ifndef RONNY_FLASH_H
#define RONNY_FLASH_H

#include <stdint.h>

#ifdef RONNY_FLASH_HEADER
#include RONNY_FLASH_HEADER
#else
#define RONNY_FLASH_STORAGE
#define ronny_flash_read_u8(address) (*(const uint8_t *)(address))
#define ronny_flash_read_u16(address) (*(const uint16_t *)(address))
#endif

#endif /* RONNY_FLASH_H */
