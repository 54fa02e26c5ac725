#include "core/calibration/calibration_memory.h"

#include <string.h>

static uint8_t memory_read(void *context, uint16_t address)
{
    const calibration_memory *memory = (const calibration_memory *)context;
    return address < CALIBRATION_EEPROM_SIZE ? memory->bytes[address] : CALIBRATION_EEPROM_ERASED;
}

static void memory_write(void *context, uint16_t address, uint8_t value)
{
    calibration_memory *memory = (calibration_memory *)context;
    if (address < CALIBRATION_EEPROM_SIZE) {
        memory->bytes[address] = value;
        memory->writes++;
    }
}

void calibration_memory_erase(calibration_memory *memory)
{
    memset(memory->bytes, CALIBRATION_EEPROM_ERASED, sizeof memory->bytes);
    memory->writes = 0;
}

calibration_eeprom calibration_memory_port(calibration_memory *memory)
{
    calibration_eeprom port;
    port.context = memory;
    port.read = memory_read;
    port.write = memory_write;
    return port;
}

void calibration_memory_store_defaults(calibration_memory *memory, const calibration_layout *layout)
{
    calibration_block block;
    calibration_eeprom port = calibration_memory_port(memory);
    calibration_init(&block, layout);
    calibration_attach(&block, &port);
    calibration_write(&block, RONNY_CALIBRATION_BLOCK_FIELD, 0);
}
