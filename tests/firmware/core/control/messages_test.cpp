// What the control unit sends and accepts on the bus, as exact bytes.
#include <gtest/gtest.h>

#include "core/bus/bus_address.h"
#include "core/control/mission/mission_steps.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;
using control_test::SentFrame;

namespace {

std::vector<uint8_t> bytes(std::initializer_list<uint8_t> list)
{
    return std::vector<uint8_t>(list);
}

TEST(ControlMessages, ModeChangesAreSentToThePcThroughTheCommUnit)
{
    Fixture f;
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now);
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now); // no change: nothing sent
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    ASSERT_EQ(f.rec.frames.size(), 5u);
    // The 2015 table (2015 system section 2.2): 0x32 manual, 0x31 autonomous, one byte each; after
    // the first switch position the regulator settings (0x36: KP byte 100,
    // KD byte 145, trim +4), once; each followed by the mission phase (0x37:
    // 12 manual, 0 idle) in the start area (17, 16).
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x32}));
    EXPECT_EQ(f.rec.frames[1].bytes, bytes({0x36, 100, 145, 4}));
    EXPECT_EQ(f.rec.frames[2].bytes, bytes({0x37, 12, 17, 16}));
    EXPECT_EQ(f.rec.frames[3].bytes, bytes({0x31}));
    EXPECT_EQ(f.rec.frames[4].bytes, bytes({0x37, 0, 17, 16}));
    for (const SentFrame &frame : f.rec.frames) {
        EXPECT_EQ(frame.address, BUS_ADDRESS_COMM);
    }
}

TEST(ControlMessages, StartButtonAnnouncesAutonomousModeAndEntersTheMaze)
{
    Fixture f;
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    f.rec.frames.clear();
    control_start_button(&f.unit, f.now);
    ASSERT_EQ(f.rec.frames.size(), 3u);
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x31}));
    EXPECT_EQ(f.rec.frames[1].bytes, bytes({0x36, 100, 145, 4})); // at every start
    EXPECT_EQ(f.rec.frames[2].bytes, bytes({0x37, 1, 17, 16}));    // enter_maze, in the start area
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
    // A second press during the mission changes nothing.
    control_start_button(&f.unit, f.now);
    EXPECT_EQ(f.rec.frames.size(), 3u);
}

TEST(ControlMessages, MappingASquareSendsSquareAndWallsOnce)
{
    Fixture f;
    f.unit.mission.position = control_map_start();
    f.unit.mission.heading = CONTROL_NORTH;
    // Wall left and ahead, open right.
    f.sensors(140, 140, control_test::kOpen, control_test::kOpen, 230);
    control_steps_map_here(&f.unit);
    ASSERT_EQ(f.rec.frames.size(), 3u);
    // 0x33 drivable (16,16); 0x34 wall ahead (15,16); 0x34 wall left (16,15).
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x33, 16, 16}));
    EXPECT_EQ(f.rec.frames[1].bytes, bytes({0x34, 15, 16}));
    EXPECT_EQ(f.rec.frames[2].bytes, bytes({0x34, 16, 15}));
    for (const SentFrame &frame : f.rec.frames) {
        EXPECT_EQ(frame.address, BUS_ADDRESS_COMM);
    }
    control_steps_map_here(&f.unit); // nothing new
    EXPECT_EQ(f.rec.frames.size(), 3u);
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{15, 16}), CONTROL_CELL_WALL);
    EXPECT_EQ(control_map_cell(&f.unit, control_coordinate{16, 17}), CONTROL_CELL_UNMAPPED);
}

TEST(ControlMessages, MappingFacingEastUsesTheRotatedNeighbours)
{
    Fixture f;
    f.unit.mission.position = control_coordinate{10, 20};
    f.unit.mission.heading = CONTROL_EAST;
    // Wall on the right only (south when facing east).
    f.sensors(control_test::kOpen, control_test::kOpen, 140, 140, control_test::kOpen);
    control_steps_map_here(&f.unit);
    ASSERT_EQ(f.rec.frames.size(), 2u);
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x33, 10, 20}));
    EXPECT_EQ(f.rec.frames[1].bytes, bytes({0x34, 11, 20}));
}

TEST(ControlMessages, PositionAndGoal)
{
    Fixture f;
    f.unit.mission.position = control_coordinate{16, 16};
    f.unit.mission.heading = CONTROL_WEST;
    control_steps_advance(&f.unit);
    ASSERT_EQ(f.rec.frames.size(), 1u);
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x30, 16, 15}));
    control_report_goal(&f.unit.reporter, control_coordinate{3, 4});
    EXPECT_EQ(f.rec.frames.back().bytes, bytes({0x35, 3, 4}));
}

TEST(ControlMessages, RefusedFramesAreCounted)
{
    Fixture f;
    f.rec.refuseFrames = true;
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now);
    EXPECT_EQ(control_send_failures(&f.unit), 3u); // 0x32, 0x36 and 0x37
}

TEST(ControlMessages, KpKdAndTrimFromThePc)
{
    Fixture f;
    f.byteCommand(RONNY_HDR_SET_KP, 100);
    f.byteCommand(RONNY_HDR_SET_KD, 145);
    EXPECT_EQ(control_kp(&f.unit), 3200);
    EXPECT_EQ(control_kd(&f.unit), 4640);
    f.byteCommand(RONNY_HDR_SET_KP, 1);
    f.byteCommand(RONNY_HDR_SET_KD, 255);
    EXPECT_EQ(control_kp(&f.unit), 32);
    EXPECT_EQ(control_kd(&f.unit), 8160);
    f.byteCommand(RONNY_HDR_SET_MOTOR_TRIM, static_cast<uint8_t>(-5));
    EXPECT_EQ(control_motor_trim(&f.unit), -5);
    EXPECT_EQ(control_ignored_frames(&f.unit), 0u);
    // Every change is reported with the values now in use.
    const std::vector<SentFrame> reports = f.rec.framesWith(RONNY_HDR_REGULATOR_SETTINGS);
    ASSERT_EQ(reports.size(), 5u);
    EXPECT_EQ(reports[0].bytes, bytes({0x36, 100, 145, 4}));
    EXPECT_EQ(reports[3].bytes, bytes({0x36, 1, 255, 4}));
    EXPECT_EQ(reports[4].bytes, bytes({0x36, 1, 255, 0xFB}));
    EXPECT_EQ(reports[4].address, BUS_ADDRESS_COMM);
}

TEST(ControlMessages, TheRegulatorSettingsAreSentOnRequest)
{
    Fixture f;
    f.command(RONNY_HDR_REQUEST_REGULATOR_SETTINGS);
    ASSERT_EQ(f.rec.frames.size(), 1u);
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0x36, 100, 145, 4}));
    EXPECT_EQ(f.rec.frames[0].address, BUS_ADDRESS_COMM);
    EXPECT_EQ(control_ignored_frames(&f.unit), 0u);
}

// 0xD1 goes to the comm unit's buzzer, although its bits name the sensor unit.
TEST(ControlMessages, SoundGoesToTheCommUnit)
{
    Fixture f;
    control_report_sound(&f.unit.reporter, RONNY_SOUND_TUNE_SIREN);
    control_report_sound(&f.unit.reporter, RONNY_SOUND_STOP);
    ASSERT_EQ(f.rec.frames.size(), 2u);
    EXPECT_EQ(f.rec.frames[0].bytes, bytes({0xD1, 1}));
    EXPECT_EQ(f.rec.frames[1].bytes, bytes({0xD1, 11}));
    EXPECT_EQ(f.rec.frames[0].address, BUS_ADDRESS_COMM);
}

TEST(ControlMessages, BadFramesAreCountedAndIgnored)
{
    Fixture f;
    const uint8_t unknown[] = {0x00};
    f.frame(unknown, 1);
    const uint8_t shortKp[] = {RONNY_HDR_SET_KP};
    f.frame(shortKp, 1);
    const uint8_t notForControl[] = {RONNY_HDR_CALIBRATE_TAPE_SENSOR};
    f.frame(notForControl, 1);
    f.frame(nullptr, 3);
    EXPECT_EQ(control_ignored_frames(&f.unit), 4u);
    EXPECT_EQ(control_kp(&f.unit), 3200);
}

TEST(ControlMessages, OdometryAndSensorsAreTaken)
{
    Fixture f;
    f.odometry(5, -3);
    f.odometry(-2, 10);
    EXPECT_EQ(f.unit.motion.odometry_mm, 3);
    EXPECT_EQ(f.unit.motion.rotation_deg, -7); // 7 degrees to the left
    f.sensors(1, 2, 3, 4, 500);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_REAR], 4);
    EXPECT_EQ(f.unit.motion.front_mm, 500);
}

// As in 2015 the claw gets no pulse until it is first opened; the pulses
// are 2015's OCR2A 75 and 130 at 12.8 us a count, open the shorter one.
TEST(ControlMessages, InitGivesTheClawNoPulseAndStopsTheMotors)
{
    Fixture f;
    ASSERT_EQ(f.rec.claw.size(), 1u);
    EXPECT_EQ(f.rec.claw.back(), CONTROL_CLAW_NO_PULSE);
    EXPECT_EQ(control_claw_pulse(&f.unit), 0u);
    ASSERT_FALSE(f.rec.motors.empty());
    EXPECT_EQ(f.rec.motors.back().leftPwm, 0);
    EXPECT_EQ(f.rec.motors.back().rightPwm, 0);
    EXPECT_EQ(CONTROL_CLAW_OPEN_PULSE_US, 75u * 128u / 10u);
    EXPECT_EQ(CONTROL_CLAW_CLOSED_PULSE_US, 130u * 128u / 10u);
    // Starting a mission does not command it either.
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    control_start_button(&f.unit, f.now);
    f.ticks(10);
    EXPECT_EQ(f.rec.claw.size(), 1u);
}

} // namespace
