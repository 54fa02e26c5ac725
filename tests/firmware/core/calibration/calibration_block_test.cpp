// The calibration block in EEPROM, by what the EEPROM holds and what a unit
// loads from it: blank and damaged blocks give the defaults and say so; a
// write is read back from the EEPROM and survives a restart (a new block
// loaded from the same bytes). The control unit's layout is the example.
#include <gtest/gtest.h>

#include <cstring>

#include "core/calibration/calibration_block.h"
#include "core/calibration/calibration_crc.h"
#include "core/calibration/calibration_memory.h"
#include "core/control/control_calibration.h"
#include "core/control/control_drive.h"
#include "core/control/control_motion.h"

namespace {

struct Eeprom {
    calibration_memory memory{};
    Eeprom() { calibration_memory_erase(&memory); }
    calibration_eeprom port() { return calibration_memory_port(&memory); }
};

// A unit's block freshly loaded from the EEPROM, as at power-on.
calibration_block powerOn(Eeprom &eeprom)
{
    calibration_block block;
    calibration_init(&block, &control_calibration_layout);
    const calibration_eeprom port = eeprom.port();
    calibration_attach(&block, &port);
    return block;
}

// The compile-time constants the defaults must be (control_calibration.h).
void expectTodaysConstants(const calibration_block &block)
{
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 256);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_BRAKE_MM_PER_100_PWM), CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_BRAKE_LEAD_MM), CONTROL_BRAKE_LEAD_MM);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_ROTATE_BRAKE_DEG_PER_100_PWM),
              CONTROL_ROTATE_BRAKE_DEG_PER_100_PWM);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_ARC_LAG_MM), CONTROL_ARC_LAG_MM);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_MOTOR_TRIM), CONTROL_TRIM_DEFAULT);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_START_PRESSED_LEVEL), 0);
}

TEST(CalibrationCrc, GivesTheCcittFalseCheckValue)
{
    // The catalogue's check value of CRC-16/CCITT-FALSE.
    uint16_t crc = CALIBRATION_CRC_INITIAL;
    for (const char *c = "123456789"; *c; ++c)
        crc = calibration_crc_add(crc, static_cast<uint8_t>(*c));
    EXPECT_EQ(crc, 0x29B1);
}

TEST(CalibrationBlock, BlankEepromGivesTheDefaultsAndSaysBlank)
{
    Eeprom eeprom;
    const calibration_block block = powerOn(eeprom);
    EXPECT_EQ(block.status, RONNY_CALIBRATION_BLANK);
    EXPECT_EQ(block.version, 0xFF);
    expectTodaysConstants(block);
    EXPECT_EQ(block.pending & 1u, 1u) << "the block's read-back must tell the PC";
    EXPECT_EQ(eeprom.memory.writes, 0u) << "loading writes nothing";
}

TEST(CalibrationBlock, AWrittenFieldIsReadBackAndSurvivesARestart)
{
    Eeprom eeprom;
    calibration_block block = powerOn(eeprom);
    EXPECT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 298), RONNY_CALIBRATION_OK);
    EXPECT_EQ(block.status, RONNY_CALIBRATION_OK);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 298);

    // The documented layout (docs/firmware.md): version 1, 7 fields, field 1 big-endian.
    EXPECT_EQ(eeprom.memory.bytes[0], 1);
    EXPECT_EQ(eeprom.memory.bytes[1], RONNY_CONTROL_CAL_COUNT);
    EXPECT_EQ(eeprom.memory.bytes[2], 0x01);
    EXPECT_EQ(eeprom.memory.bytes[3], 0x2A);

    const calibration_block restarted = powerOn(eeprom);
    EXPECT_EQ(restarted.status, RONNY_CALIBRATION_OK);
    EXPECT_EQ(restarted.version, CALIBRATION_BLOCK_VERSION);
    EXPECT_EQ(restarted.pending, 0u) << "a valid block is not announced";
    EXPECT_EQ(calibration_value(&restarted, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 298);
    EXPECT_EQ(calibration_value(&restarted, RONNY_CONTROL_CAL_MOTOR_TRIM), CONTROL_TRIM_DEFAULT);
}

TEST(CalibrationBlock, EveryFlippedByteIsDamagedOrAnUnknownVersionAndGivesTheDefaults)
{
    Eeprom written;
    calibration_block block = powerOn(written);
    ASSERT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_MOTOR_TRIM, -7), RONNY_CALIBRATION_OK);
    for (unsigned at = 0; at < CALIBRATION_BLOCK_BYTES(RONNY_CONTROL_CAL_COUNT); ++at) {
        for (uint8_t mask : {uint8_t(0x01), uint8_t(0x80)}) {
            SCOPED_TRACE("byte " + std::to_string(at) + " mask " + std::to_string(mask));
            Eeprom eeprom;
            std::memcpy(eeprom.memory.bytes, written.memory.bytes, sizeof eeprom.memory.bytes);
            eeprom.memory.bytes[at] ^= mask;
            const calibration_block loaded = powerOn(eeprom);
            EXPECT_EQ(loaded.status, at == 0 ? RONNY_CALIBRATION_UNKNOWN_VERSION : RONNY_CALIBRATION_DAMAGED);
            expectTodaysConstants(loaded);
            EXPECT_EQ(loaded.pending & 1u, 1u);
        }
    }
}

TEST(CalibrationBlock, AShortBlockIsDamaged)
{
    // A write cut off after the values (power lost): the CRC bytes erased.
    Eeprom eeprom;
    calibration_block block = powerOn(eeprom);
    ASSERT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_ARC_LAG_MM, 25), RONNY_CALIBRATION_OK);
    eeprom.memory.bytes[2 + 2 * RONNY_CONTROL_CAL_COUNT] = 0xFF;
    eeprom.memory.bytes[3 + 2 * RONNY_CONTROL_CAL_COUNT] = 0xFF;
    const calibration_block loaded = powerOn(eeprom);
    EXPECT_EQ(loaded.status, RONNY_CALIBRATION_DAMAGED);
    expectTodaysConstants(loaded);
}

TEST(CalibrationBlock, UnknownFieldsAndValuesOutOfRangeAreRejectedWithNothingWritten)
{
    Eeprom eeprom;
    calibration_block block = powerOn(eeprom);
    EXPECT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_COUNT + 1, 1), RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_START_PRESSED_LEVEL, 2), RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 0), RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(calibration_write(&block, RONNY_CALIBRATION_BLOCK_FIELD, 1), RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(eeprom.memory.writes, 0u);
    EXPECT_EQ(block.status, RONNY_CALIBRATION_BLANK);
    expectTodaysConstants(block);
}

TEST(CalibrationBlock, FieldZeroWritesTheWholeBlockWithTheDefaults)
{
    Eeprom eeprom;
    calibration_block block = powerOn(eeprom);
    ASSERT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_MOTOR_TRIM, 20), RONNY_CALIBRATION_OK);
    ASSERT_EQ(calibration_write(&block, RONNY_CALIBRATION_BLOCK_FIELD, 0), RONNY_CALIBRATION_OK);
    const calibration_block restarted = powerOn(eeprom);
    EXPECT_EQ(restarted.status, RONNY_CALIBRATION_OK);
    expectTodaysConstants(restarted);
}

// An EEPROM that keeps nothing (a worn-out cell, a write with the supply
// too low): the write is reported failed, not ok.
uint8_t erasedRead(void *, uint16_t) { return CALIBRATION_EEPROM_ERASED; }
void lostWrite(void *, uint16_t, uint8_t) {}

TEST(CalibrationBlock, AWriteTheEepromDoesNotKeepIsReportedFailed)
{
    calibration_block block;
    calibration_init(&block, &control_calibration_layout);
    const calibration_eeprom forgetful{nullptr, erasedRead, lostWrite};
    calibration_attach(&block, &forgetful);
    EXPECT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_MOTOR_TRIM, 9), RONNY_CALIBRATION_WRITE_FAILED);
    EXPECT_EQ(block.status, RONNY_CALIBRATION_BLANK);
    EXPECT_EQ(calibration_value(&block, RONNY_CONTROL_CAL_MOTOR_TRIM), CONTROL_TRIM_DEFAULT);
}

} // namespace

// A block an older firmware wrote, before fields were added at the end:
// the stored fields in use, the newer ones at their defaults, status ok.
TEST(CalibrationBlock, ABlockOfFewerFieldsIsAnOlderFirmwaresAndLoads)
{
    const uint8_t older = RONNY_CONTROL_CAL_COUNT - 2;
    Eeprom eeprom;
    uint8_t *bytes = eeprom.memory.bytes;
    bytes[0] = CALIBRATION_BLOCK_VERSION;
    bytes[1] = older;
    for (uint8_t i = 0; i < older; ++i) {
        const int16_t value = i == 0 ? 300 : control_calibration_layout.defaults[i];
        bytes[2 + 2 * i] = static_cast<uint8_t>(static_cast<uint16_t>(value) >> 8);
        bytes[3 + 2 * i] = static_cast<uint8_t>(value & 0xFF);
    }
    uint16_t crc = CALIBRATION_CRC_INITIAL;
    for (unsigned at = 0; at < 2u + 2u * older; ++at)
        crc = calibration_crc_add(crc, bytes[at]);
    bytes[2 + 2 * older] = static_cast<uint8_t>(crc >> 8);
    bytes[3 + 2 * older] = static_cast<uint8_t>(crc & 0xFF);

    const calibration_block loaded = powerOn(eeprom);
    EXPECT_EQ(loaded.status, RONNY_CALIBRATION_OK);
    EXPECT_EQ(calibration_value(&loaded, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 300);
    EXPECT_EQ(calibration_value(&loaded, RONNY_CONTROL_CAL_MOTOR_TRIM), CONTROL_TRIM_DEFAULT);
    EXPECT_EQ(calibration_value(&loaded, RONNY_CONTROL_CAL_START_PRESSED_LEVEL), 0);

    // The next write stores the whole block of today's fields.
    calibration_block block = loaded;
    ASSERT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_MOTOR_TRIM, 2), RONNY_CALIBRATION_OK);
    EXPECT_EQ(bytes[1], RONNY_CONTROL_CAL_COUNT);
    const calibration_block again = powerOn(eeprom);
    EXPECT_EQ(calibration_value(&again, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 300);
    EXPECT_EQ(calibration_value(&again, RONNY_CONTROL_CAL_MOTOR_TRIM), 2);
}
