/*
 * CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no
 * reflection, no final XOR): the check of the calibration block. It catches
 * every error of one or two bytes in a block this short, and a block of
 * 0xFF bytes does not check (blank is told apart from valid).
 * "123456789" gives 0x29B1.
 */
#ifndef RONNY_CALIBRATION_CRC_H
#define RONNY_CALIBRATION_CRC_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CALIBRATION_CRC_INITIAL 0xFFFFu

/* The CRC so far, extended by one byte (bit by bit: no table in flash). */
uint16_t calibration_crc_add(uint16_t crc, uint8_t byte);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_CALIBRATION_CRC_H */
