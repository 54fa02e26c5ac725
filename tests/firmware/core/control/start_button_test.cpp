// The start button as a person at the track presses it: the raw pin level
// each 2 ms tick, as the chip's main loop hands it to the core, and what the
// unit then sends (0x31 autonomous_mode, 0x37 enter_maze) and drives.
#include <functional>

#include <gtest/gtest.h>

#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;

namespace {

// The chip's main loop from power-on: the switch's first position, then at
// each tick the button's raw level and the core's tick.
struct PoweredRobot {
    Fixture f;
    explicit PoweredRobot(control_mode mode = CONTROL_MODE_AUTONOMOUS)
    {
        control_mode_switch(&f.unit, mode, f.now);
        f.rec.frames.clear();
    }
    // Runs `ms` milliseconds with the button as `pressedAt(now)` says.
    void run(uint32_t ms, const std::function<bool(uint32_t)> &pressedAt)
    {
        for (uint32_t end = f.now + ms; f.now < end;) {
            f.now += 2;
            control_start_button_reading(&f.unit, pressedAt(f.now) ? 1u : 0u, f.now);
            control_tick(&f.unit, f.now);
        }
    }
    void hold(uint32_t ms) { run(ms, [](uint32_t) { return true; }); }
    void release(uint32_t ms) { run(ms, [](uint32_t) { return false; }); }
    // Times the unit announced a mission start (0x31 then enter_maze).
    size_t starts() const
    {
        size_t n = 0;
        for (const auto &frame : f.rec.framesWith(RONNY_HDR_MISSION_PHASE))
            n += frame.bytes[1] == RONNY_PHASE_ENTER_MAZE ? 1 : 0;
        return n;
    }
    bool driving() const
    {
        return control_left_motor(&f.unit).pwm > 0 && control_right_motor(&f.unit).pwm > 0;
    }
};

} // namespace

TEST(StartButton, HeldWhileSwitchedOnStartsOnceTheReadingIsSteady)
{
    PoweredRobot robot;
    robot.hold(18); // nine readings: not yet a press (a bounce could be this long)
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_IDLE);
    robot.hold(2);  // the tenth steady reading, 20 ms after power-on
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_ENTER_MAZE);
    ASSERT_FALSE(robot.f.rec.framesWith(RONNY_HDR_AUTONOMOUS_MODE).empty());
    robot.hold(500); // still held: one mission, and it drives
    EXPECT_EQ(robot.starts(), 1u);
    EXPECT_TRUE(robot.driving());
}

TEST(StartButton, PressedWhileTheUnitsBootStarts)
{
    // Pressed before init, let go 60 ms after it: the first readings are
    // already "pressed"; the rule of before saw only the release.
    PoweredRobot robot;
    robot.run(300, [](uint32_t now) { return now <= 60; });
    EXPECT_EQ(robot.starts(), 1u);
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_ENTER_MAZE);
    EXPECT_TRUE(robot.driving());
}

TEST(StartButton, PressedAfterInitStartsAtThePressNotTheRelease)
{
    PoweredRobot robot;
    robot.release(1000);
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_IDLE);
    robot.hold(20);
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_ENTER_MAZE);
    robot.release(100);
    EXPECT_EQ(robot.starts(), 1u);
}

TEST(StartButton, ABounceShorterThanTwentyMillisecondsIsNoPress)
{
    PoweredRobot robot;
    robot.release(100);
    robot.run(400, [](uint32_t now) { return (now / 2) % 8 < 4; }); // 8 ms on, 8 ms off
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_IDLE);
    EXPECT_EQ(robot.starts(), 0u);
}

TEST(StartButton, APressThatChattersStartsOneMission)
{
    PoweredRobot robot;
    robot.release(100);
    robot.run(10, [](uint32_t now) { return (now / 2) % 2 == 0; }); // contact bounce
    robot.hold(200);
    robot.run(10, [](uint32_t now) { return (now / 2) % 2 == 0; });
    robot.release(100);
    EXPECT_EQ(robot.starts(), 1u);
}

TEST(StartButton, AButtonStillHeldWhenTheMissionEndsStartsNoOther)
{
    PoweredRobot robot;
    robot.hold(100);
    ASSERT_EQ(robot.starts(), 1u);
    // The mission ends (the switch to manual and back) while the button is held.
    control_mode_switch(&robot.f.unit, CONTROL_MODE_MANUAL, robot.f.now);
    control_mode_switch(&robot.f.unit, CONTROL_MODE_AUTONOMOUS, robot.f.now);
    robot.hold(1000);
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_IDLE);
    // Let go and press again: the next mission.
    robot.release(100);
    robot.hold(100);
    EXPECT_EQ(robot.starts(), 2u);
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_ENTER_MAZE);
}

TEST(StartButton, APressInManualModeIsUsedUp)
{
    PoweredRobot robot(CONTROL_MODE_MANUAL);
    robot.hold(500); // held at power-on in manual: manual ignores the button
    EXPECT_EQ(control_current_mode(&robot.f.unit), CONTROL_MODE_MANUAL);
    control_mode_switch(&robot.f.unit, CONTROL_MODE_AUTONOMOUS, robot.f.now);
    robot.hold(500); // still the same press: the switch is not the start
    EXPECT_EQ(control_state(&robot.f.unit), CONTROL_MISSION_IDLE);
    robot.release(100);
    robot.hold(100);
    EXPECT_EQ(robot.starts(), 1u);
}
