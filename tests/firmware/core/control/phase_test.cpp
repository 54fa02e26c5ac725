// The mission phase the control unit reports (0x37) and the stall watch that
// aborts a mission whose wheels do not turn, as exact bytes on the bus.
#include <gtest/gtest.h>

#include "core/bus/bus_address.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;
using control_test::kOpen;
using control_test::kWallMm;
using control_test::SentFrame;

namespace {

std::vector<std::vector<uint8_t>> phaseFrames(const Fixture &f)
{
    std::vector<std::vector<uint8_t>> out;
    for (const SentFrame &frame : f.rec.framesWith(RONNY_HDR_MISSION_PHASE))
        out.push_back(frame.bytes);
    return out;
}

// Autonomous, the start button pressed: the mission enters the maze.
void startMission(Fixture &f)
{
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    control_start_button(&f.unit, f.now);
    f.rec.frames.clear();
}

// The wire's phase bytes (docs/protocol.md), written out: 0 idle ... 12 manual.
enum WirePhase : uint8_t {
    kIdle = 0,
    kEnterMaze = 1,
    kSearch = 2,
    kReturn = 3,
    kGrabPackage = 4,
    kNavigateToGoal = 5,
    kDropPackage = 6,
    kEnd = 7,
    kDone = 8,
    kAbortedSwitch = 9,
    kAbortedCollision = 10,
    kAbortedStall = 11,
    kManual = 12
};

TEST(ControlPhase, EveryStateIsReportedAsItsPhaseAndNavigateAsWhatItServes)
{
    struct Case {
        control_mission_state state;
        control_mission_state followUp;
        uint8_t phase;
    };
    const Case cases[] = {
        {CONTROL_MISSION_IDLE, CONTROL_MISSION_IDLE, kIdle},
        {CONTROL_MISSION_ENTER_MAZE, CONTROL_MISSION_IDLE, kEnterMaze},
        {CONTROL_MISSION_SEARCH, CONTROL_MISSION_IDLE, kSearch},
        {CONTROL_MISSION_NAVIGATE, CONTROL_MISSION_SEARCH, kSearch},
        {CONTROL_MISSION_RETURN, CONTROL_MISSION_IDLE, kReturn},
        {CONTROL_MISSION_NAVIGATE, CONTROL_MISSION_GRAB_PACKAGE, kReturn},
        {CONTROL_MISSION_GRAB_PACKAGE, CONTROL_MISSION_IDLE, kGrabPackage},
        {CONTROL_MISSION_NAVIGATE, CONTROL_MISSION_DROP_PACKAGE, kNavigateToGoal},
        {CONTROL_MISSION_DROP_PACKAGE, CONTROL_MISSION_IDLE, kDropPackage},
        {CONTROL_MISSION_END, CONTROL_MISSION_IDLE, kEnd},
        {CONTROL_MISSION_NAVIGATE, CONTROL_MISSION_END, kEnd},
        {CONTROL_MISSION_DONE, CONTROL_MISSION_IDLE, kDone},
    };
    for (const Case &c : cases) {
        Fixture f;
        control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
        f.unit.mission.state = static_cast<uint8_t>(c.state);
        f.unit.mission.follow_up = static_cast<uint8_t>(c.followUp);
        f.unit.mission.position = control_coordinate{9, 20};
        f.rec.frames.clear();
        control_phase_update(&f.unit);
        const std::vector<std::vector<uint8_t>> expected =
            c.phase == kIdle ? std::vector<std::vector<uint8_t>>{} // unchanged since the switch
                             : std::vector<std::vector<uint8_t>>{{0x37, c.phase, 9, 20}};
        EXPECT_EQ(phaseFrames(f), expected) << control_mission_state_name(c.state) << " then "
                                            << control_mission_state_name(c.followUp);
    }
}

TEST(ControlPhase, EnteringTheMazeThenSearchingIsReportedOnceEachWithTheSquare)
{
    Fixture f;
    startMission(f);
    // Enter maze drives north; its tape and 200 mm more end it at the start square.
    f.tape();
    for (int i = 0; i < 40; ++i) {
        f.odometry(5, 0);
        f.ticks(5);
    }
    ASSERT_EQ(control_state(&f.unit), CONTROL_MISSION_SEARCH);
    const auto phases = phaseFrames(f);
    ASSERT_GE(phases.size(), 1u);
    EXPECT_EQ(phases[0], (std::vector<uint8_t>{0x37, kSearch, 16, 16}));
    EXPECT_EQ(phases.size(), 1u) << "search drives on into the maze: still search";
    EXPECT_EQ(f.rec.framesWith(RONNY_HDR_MISSION_PHASE)[0].address, BUS_ADDRESS_COMM);
}

TEST(ControlPhase, TheRequestIsAnsweredEvenWithoutAChange)
{
    Fixture f;
    startMission(f);
    f.command(RONNY_HDR_REQUEST_MISSION_PHASE);
    f.command(RONNY_HDR_REQUEST_MISSION_PHASE);
    EXPECT_EQ(phaseFrames(f), (std::vector<std::vector<uint8_t>>{{0x37, kEnterMaze, 17, 16},
                                                                   {0x37, kEnterMaze, 17, 16}}));
    EXPECT_EQ(control_ignored_frames(&f.unit), 0u);
}

TEST(ControlPhase, TheManualSwitchAbortsTheMissionFirstThenSaysManual)
{
    Fixture f;
    startMission(f);
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now);
    ASSERT_EQ(f.rec.frames.size(), 3u);
    EXPECT_EQ(f.rec.frames[0].bytes, (std::vector<uint8_t>{0x37, kAbortedSwitch, 17, 16}));
    EXPECT_EQ(f.rec.frames[1].bytes, (std::vector<uint8_t>{0x32}));
    EXPECT_EQ(f.rec.frames[2].bytes, (std::vector<uint8_t>{0x37, kManual, 17, 16}));
    f.rec.frames.clear();
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    EXPECT_EQ(phaseFrames(f), (std::vector<std::vector<uint8_t>>{{0x37, kIdle, 17, 16}}));
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_IDLE);
}

TEST(ControlPhase, AReportTheBusRefusedIsSentAtTheNextInput)
{
    Fixture f;
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    f.rec.frames.clear();
    f.rec.refuseFrames = true;
    control_start_button(&f.unit, f.now);
    EXPECT_TRUE(phaseFrames(f).empty());
    f.rec.refuseFrames = false;
    f.ticks(1);
    EXPECT_EQ(phaseFrames(f), (std::vector<std::vector<uint8_t>>{{0x37, kEnterMaze, 17, 16}}));
    f.ticks(1);
    EXPECT_EQ(phaseFrames(f).size(), 1u);
}

// Enter maze drives at PWM 110: without odometry the wheels are not turning.
TEST(ControlStall, WheelsDrivenWithoutOdometryForASecondAbortAsAStall)
{
    Fixture f;
    startMission(f);
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, kOpen);
    f.ticks(400); // 0.8 s
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
    f.ticks(150);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ABORTED);
    EXPECT_EQ(phaseFrames(f), (std::vector<std::vector<uint8_t>>{{0x37, kAbortedStall, 17, 16}}));
    EXPECT_EQ(control_left_motor(&f.unit).pwm, 0);
    EXPECT_EQ(control_right_motor(&f.unit).pwm, 0);
    ASSERT_FALSE(f.rec.leds.empty());
    EXPECT_EQ(f.rec.leds.back(), CONTROL_LED_RED);
    // It stays stopped; the start button begins a new mission.
    f.ticks(500);
    EXPECT_EQ(control_left_motor(&f.unit).pwm, 0);
    control_start_button(&f.unit, f.now);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
    EXPECT_EQ(phaseFrames(f).back(), (std::vector<uint8_t>{0x37, kEnterMaze, 17, 16}));
}

TEST(ControlStall, StuckWithAWallInsideTheFrontSensorsRangeIsACollision)
{
    Fixture f;
    startMission(f);
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, RONNY_IR_BELOW_RANGE);
    f.ticks(550);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ABORTED);
    EXPECT_EQ(phaseFrames(f), (std::vector<std::vector<uint8_t>>{{0x37, kAbortedCollision, 17, 16}}));
}

TEST(ControlStall, OdometryKeepsTheMissionGoingAndStandingStillIsNoStall)
{
    Fixture f;
    startMission(f);
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, kOpen);
    // The odometry of a robot creeping on: 1 mm every 0.2 s for 3 s.
    for (int i = 0; i < 15; ++i) {
        f.ticks(100);
        f.odometry(1, 0);
    }
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
    // In manual mode the PC's commands drive; nothing watches the wheels.
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now);
    for (int i = 0; i < 100; ++i) {
        f.command(RONNY_HDR_DRIVE_FORWARD);
        f.ticks(25);
    }
    EXPECT_EQ(control_current_mode(&f.unit), CONTROL_MODE_MANUAL);
    EXPECT_EQ(phaseFrames(f).back(), (std::vector<uint8_t>{0x37, kManual, 17, 16}));
}

} // namespace
