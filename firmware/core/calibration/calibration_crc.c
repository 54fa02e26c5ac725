#include "core/calibration/calibration_crc.h"

#define CALIBRATION_CRC_POLYNOMIAL 0x1021u

uint16_t calibration_crc_add(uint16_t crc, uint8_t byte)
{
    uint8_t bit;
    crc = (uint16_t)(crc ^ ((uint16_t)byte << 8));
    for (bit = 0; bit < 8u; ++bit) {
        crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ CALIBRATION_CRC_POLYNOMIAL) : (uint16_t)(crc << 1);
    }
    return crc;
}
