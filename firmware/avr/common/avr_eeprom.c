#include "avr/common/avr_eeprom.h"

#include <avr/eeprom.h>
#include <stdint.h>

static uint8_t read_byte(void *context, uint16_t address)
{
    (void)context;
    return eeprom_read_byte((const uint8_t *)(uintptr_t)address);
}

static void write_byte(void *context, uint16_t address, uint8_t value)
{
    (void)context;
    eeprom_update_byte((uint8_t *)(uintptr_t)address, value);
}

const calibration_eeprom avr_eeprom = {0, read_byte, write_byte};
