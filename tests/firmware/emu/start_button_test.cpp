// The project's images on the emulated robot, the start button on the
// control chip's pin PD0 pressed at three moments a person presses it: held
// while switching on, pressed while the chips boot, pressed later. Each
// time the robot must start: it announces autonomous mode again (0x31, the
// first one comes with the switch at power-on) and drives forward out of
// the start area (the world's true pose).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/firmware/emu/emu_test_support.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::emu::test {
namespace {

constexpr SimTime kStartMs = sim::kMillisecond;

struct StartRun {
    uint32_t autonomousReports = 0;
    double forwardMm = 0.0;
};

// Presses at `pressAt` for `holdFor`, then runs to `until` (all from power-on).
StartRun pressAndRun(SimTime pressAt, SimTime holdFor, SimTime until)
{
    EmulatorOptions options;
    options.world.irNoiseScale = 0.0;
    EmulatedRobot robot(loadTestMaze("01-straight.txt"), projectImages(), options);
    const sim::Pose start = robot.world().pose();
    if (pressAt > 0)
        robot.runUntil(pressAt);
    robot.pressStart(holdFor);
    while (robot.now() < until && !robot.crash()) {
        robot.runUntil(std::min(until, robot.now() + 100 * kStartMs));
        robot.pcRead();
    }
    EXPECT_FALSE(robot.crash()) << robot.crash()->describe();
    const sim::Pose &pose = robot.world().pose();
    StartRun run;
    run.autonomousReports = robot.pcStream().countOf(RONNY_MSG_AUTONOMOUS_MODE);
    run.forwardMm = (pose.position.x - start.position.x) * std::cos(start.heading) +
                    (pose.position.y - start.position.y) * std::sin(start.heading);
    return run;
}

TEST(StartButton, HeldWhileSwitchedOnTheRobotStarts)
{
    const StartRun run = pressAndRun(0, 1500 * kStartMs, 1500 * kStartMs);
    EXPECT_EQ(run.autonomousReports, 2u) << "power-on, then the start";
    EXPECT_GT(run.forwardMm, 100.0);
}

TEST(StartButton, PressedWhileTheChipsBootTheRobotStarts)
{
    // Pressed at power-on, before the control unit's init, let go 100 ms later.
    const StartRun run = pressAndRun(0, 100 * kStartMs, 1500 * kStartMs);
    EXPECT_EQ(run.autonomousReports, 2u);
    EXPECT_GT(run.forwardMm, 100.0);
}

TEST(StartButton, PressedAfterInitTheRobotStarts)
{
    const StartRun run = pressAndRun(500 * kStartMs, 100 * kStartMs, 2000 * kStartMs);
    EXPECT_EQ(run.autonomousReports, 2u);
    EXPECT_GT(run.forwardMm, 100.0);
}

TEST(StartButton, NotPressedTheRobotStaysInTheStartArea)
{
    // The same run without the press: what the three above are measured against.
    EmulatorOptions options;
    options.world.irNoiseScale = 0.0;
    EmulatedRobot robot(loadTestMaze("01-straight.txt"), projectImages(), options);
    const sim::Pose start = robot.world().pose();
    robot.runUntil(1500 * kStartMs);
    robot.pcRead();
    EXPECT_EQ(robot.pcStream().countOf(RONNY_MSG_AUTONOMOUS_MODE), 1u);
    EXPECT_LT(std::hypot(robot.world().pose().position.x - start.position.x,
                         robot.world().pose().position.y - start.position.y),
              1.0);
}

} // namespace
} // namespace ronny::emu::test
