// The control unit's calibration as the PC and the robot see it: the frames
// the unit sends (0x39) for a blank EEPROM, for a write (0xCD) and for a
// request (0xCE), what its EEPROM then holds after a restart, and how a
// calibrated value changes what the unit drives.
#include <gtest/gtest.h>

#include "core/bus/bus_address.h"
#include "core/calibration/calibration_memory.h"
#include "core/control/control_motion.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;
using control_test::SentFrame;

namespace {

struct Eeprom {
    calibration_memory memory{};
    Eeprom() { calibration_memory_erase(&memory); }
    calibration_eeprom port() { return calibration_memory_port(&memory); }
};

// A control unit powered on with this EEPROM.
struct CalibratedUnit {
    Fixture f;
    explicit CalibratedUnit(Eeprom &eeprom)
    {
        const calibration_eeprom port = eeprom.port();
        control_attach_eeprom(&f.unit, &port);
    }
    void write(uint8_t field, int16_t value)
    {
        uint8_t frame[RONNY_MAX_FRAME];
        const size_t n = ronny_pack_write_control_calibration(frame, sizeof frame, field, value);
        f.frame(frame, n);
    }
    std::vector<ronny_message> readBacks() const
    {
        std::vector<ronny_message> out;
        for (const SentFrame &frame : f.rec.framesWith(RONNY_HDR_CONTROL_CALIBRATION)) {
            ronny_message m{};
            EXPECT_TRUE(ronny_unpack(RONNY_DIALECT_STANDARD, frame.bytes.data(), frame.bytes.size(), &m));
            out.push_back(m);
        }
        return out;
    }
};

TEST(ControlCalibration, ABlankEepromIsToldToThePcAtPowerOn)
{
    Eeprom eeprom;
    CalibratedUnit robot(eeprom);
    const auto replies = robot.readBacks();
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].u.calibration.status, RONNY_CALIBRATION_BLANK);
    EXPECT_EQ(replies[0].u.calibration.field, RONNY_CALIBRATION_BLOCK_FIELD);
    EXPECT_EQ(replies[0].u.calibration.value, int16_t(RONNY_CONTROL_CAL_COUNT));
    EXPECT_EQ(robot.f.rec.framesWith(RONNY_HDR_CONTROL_CALIBRATION)[0].address, BUS_ADDRESS_COMM);
    EXPECT_EQ(control_motor_trim(&robot.f.unit), CONTROL_TRIM_DEFAULT);
}

TEST(ControlCalibration, AWriteIsAnsweredWithWhatTheEepromHoldsAndKeptOverARestart)
{
    Eeprom eeprom;
    {
        CalibratedUnit robot(eeprom);
        robot.f.rec.frames.clear();
        robot.write(RONNY_CONTROL_CAL_MOTOR_TRIM, -6);
        const auto replies = robot.readBacks();
        ASSERT_EQ(replies.size(), 1u);
        EXPECT_EQ(replies[0].u.calibration.status, RONNY_CALIBRATION_OK);
        EXPECT_EQ(replies[0].u.calibration.version, CALIBRATION_BLOCK_VERSION);
        EXPECT_EQ(replies[0].u.calibration.field, RONNY_CONTROL_CAL_MOTOR_TRIM);
        EXPECT_EQ(replies[0].u.calibration.value, -6);
        EXPECT_EQ(control_motor_trim(&robot.f.unit), -6) << "in use at once";
    }
    CalibratedUnit restarted(eeprom);
    EXPECT_TRUE(restarted.readBacks().empty()) << "a valid block is not announced";
    EXPECT_EQ(control_motor_trim(&restarted.f.unit), -6) << "the power-on trim";
    restarted.f.command(RONNY_HDR_REQUEST_CONTROL_CALIBRATION);
    restarted.f.ticks(RONNY_CONTROL_CAL_COUNT); // one read-back per tick after the first
    const auto all = restarted.readBacks();
    ASSERT_EQ(all.size(), RONNY_CONTROL_CAL_COUNT + 1u);
    for (unsigned field = 0; field <= RONNY_CONTROL_CAL_COUNT; ++field) {
        EXPECT_EQ(all[field].u.calibration.field, field);
        EXPECT_EQ(all[field].u.calibration.status, RONNY_CALIBRATION_OK);
    }
    EXPECT_EQ(all[RONNY_CONTROL_CAL_MOTOR_TRIM].u.calibration.value, -6);
    EXPECT_EQ(all[RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE].u.calibration.value, 256);
}

TEST(ControlCalibration, AValueOutOfRangeIsRejectedAndTheStoredOneReported)
{
    Eeprom eeprom;
    CalibratedUnit robot(eeprom);
    robot.write(RONNY_CONTROL_CAL_START_PRESSED_LEVEL, 1);
    robot.f.rec.frames.clear();
    robot.write(RONNY_CONTROL_CAL_START_PRESSED_LEVEL, 5);
    const auto replies = robot.readBacks();
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].u.calibration.status, RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(replies[0].u.calibration.value, 1);
}

TEST(ControlCalibration, RepliesTheBusRefusedGoLater)
{
    Eeprom eeprom;
    CalibratedUnit robot(eeprom);
    robot.f.rec.frames.clear();
    robot.f.rec.refuseFrames = true;
    robot.f.command(RONNY_HDR_REQUEST_CONTROL_CALIBRATION);
    robot.f.ticks(3);
    EXPECT_TRUE(robot.readBacks().empty());
    robot.f.rec.refuseFrames = false;
    robot.f.ticks(1);
    EXPECT_EQ(robot.readBacks().size(), 1u) << "one per tick: the comm unit relays both units";
    robot.f.ticks(RONNY_CONTROL_CAL_COUNT);
    EXPECT_EQ(robot.readBacks().size(), RONNY_CONTROL_CAL_COUNT + 1u);
}

// The start button's calibrated polarity: with start_pressed_level 1 a
// high PD0 is a press; with the default (0) the same level is the idle one.
TEST(ControlCalibration, TheStartButtonsPolarityDecidesWhichLevelIsAPress)
{
    for (int16_t pressedLevel : {0, 1}) {
        SCOPED_TRACE(pressedLevel);
        Eeprom eeprom;
        CalibratedUnit robot(eeprom);
        if (pressedLevel != 0)
            robot.write(RONNY_CONTROL_CAL_START_PRESSED_LEVEL, pressedLevel);
        control_mode_switch(&robot.f.unit, CONTROL_MODE_AUTONOMOUS, robot.f.now);
        for (int i = 0; i < 50; ++i) { // PD0 high for 100 ms
            robot.f.now += 2;
            control_start_button_level(&robot.f.unit, 1, robot.f.now);
            control_tick(&robot.f.unit, robot.f.now);
        }
        EXPECT_EQ(control_state(&robot.f.unit) == CONTROL_MISSION_IDLE, pressedLevel == 0);
    }
}

// Turns in place to heading 90 with the wheels' odometry coming one 0x41
// unit at a time, as long as the drive turns them; returns the units
// counted until the brake.
int unitsUntilTheBrake(const calibration_block *calibration)
{
    control_motion motion;
    control_drive drive;
    control_motion_init(&motion, calibration);
    control_drive_init(&drive);
    control_motion_rotate_to(&motion, &drive, 90);
    int units = 0;
    uint32_t now = 0;
    for (int tick = 0; tick < 5000 && drive.brake_ticks_left == 0; ++tick) {
        now += 2;
        control_motion_tick(&motion, &drive, now);
        control_drive_tick(&drive, 0);
        if (drive.current_speed > 0 && drive.pattern == CONTROL_PATTERN_ROTATE_RIGHT && tick % 2 == 0) {
            control_motion_odometry(&motion, 0, -1); // clockwise: negative in 0x41
            ++units;
        }
    }
    return units;
}

TEST(ControlCalibration, RotationUnitsPerDegreeScaleTheTurnTheUnitCommands)
{
    const int nominal = unitsUntilTheBrake(nullptr);
    Eeprom eeprom;
    calibration_block block;
    calibration_init(&block, &control_calibration_layout);
    const calibration_eeprom port = eeprom.port();
    calibration_attach(&block, &port);
    // The 2015 turn constants' 0.86 degree per unit: 298/256 units per degree.
    ASSERT_EQ(calibration_write(&block, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 298), RONNY_CALIBRATION_OK);
    const int calibrated = unitsUntilTheBrake(&block);
    EXPECT_GT(nominal, 60);
    EXPECT_LT(nominal, 90);
    // The same true angle before the brake: 298/256 times the units, within a unit of rounding.
    EXPECT_NEAR(calibrated, nominal * 298.0 / 256.0, 1.5) << nominal << " -> " << calibrated;
}

} // namespace
