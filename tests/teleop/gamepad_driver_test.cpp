// The dead-man rule, reading by reading: what drives, what stops, and the
// nonsense a broken gamepad sends.
#include <gtest/gtest.h>
#include <random>

#include "teleop/gamepad_driver.hpp"

using ronny::gamepad::GamepadReading;
using ronny::session::DriveCommand;
using ronny::teleop::GamepadDriver;
using State = GamepadDriver::State;

namespace {
GamepadReading reading(double x, double y, bool deadMan, bool stop = false)
{
    GamepadReading r;
    r.stickX = x;
    r.stickY = y;
    r.deadMan = deadMan;
    r.stop = stop;
    return r;
}

// The dead-man pressed with the stick at rest, then pushed forward.
void startDriving(GamepadDriver &driver)
{
    driver.read(reading(0, 0, true), true);
    ASSERT_EQ(driver.read(reading(0, 1, true), true).drive, DriveCommand::Forward);
}
} // namespace

TEST(GamepadDriver, TheStickDrivesWhileTheDeadManIsHeld)
{
    GamepadDriver driver;
    EXPECT_EQ(driver.state(), State::DeadManReleased);
    EXPECT_FALSE(driver.read(reading(0, 0, true), true).drive);
    EXPECT_EQ(driver.state(), State::Ready);
    EXPECT_EQ(driver.read(reading(1, 0, true), true).drive, DriveCommand::RotateRight);
    EXPECT_EQ(driver.state(), State::Driving);
    const auto centred = driver.read(reading(0.1, -0.1, true), true);
    EXPECT_FALSE(centred.drive);
    EXPECT_FALSE(centred.stop);
}

TEST(GamepadDriver, LettingGoOfTheDeadManStopsAtOnce)
{
    GamepadDriver driver;
    startDriving(driver);
    const auto released = driver.read(reading(0, 1, false), true);
    EXPECT_FALSE(released.drive);
    EXPECT_TRUE(released.stop);
    // Once: the next readings without it ask nothing.
    EXPECT_FALSE(driver.read(reading(0, 0.9, false), true).stop);
}

TEST(GamepadDriver, ADeadManNeverUsedAsksNoStop)
{
    GamepadDriver driver;
    driver.read(reading(0, 0, true), true);
    EXPECT_FALSE(driver.read(reading(0, 0, false), true).stop);
}

TEST(GamepadDriver, AStickPushedBeforeTheDeadManMustComeBackFirst)
{
    GamepadDriver driver;
    EXPECT_FALSE(driver.read(reading(0, 1, false), true).drive);
    EXPECT_FALSE(driver.read(reading(0, 1, true), true).drive);
    EXPECT_EQ(driver.state(), State::CentreFirst);
    driver.read(reading(0, 0, true), true);
    EXPECT_EQ(driver.read(reading(0, 1, true), true).drive, DriveCommand::Forward);
}

TEST(GamepadDriver, NothingDrivesUnarmedAndArmingNeedsTheCentreAgain)
{
    GamepadDriver driver;
    driver.read(reading(0, 0, true), false);
    EXPECT_FALSE(driver.read(reading(0, 1, true), false).drive);
    EXPECT_FALSE(driver.read(reading(0, 1, true), true).drive); // armed, the stick still pushed
    driver.read(reading(0, 0, true), true);
    EXPECT_EQ(driver.read(reading(0, -1, true), true).drive, DriveCommand::Backward);
}

TEST(GamepadDriver, TheStopButtonStopsAndTheStickMustComeBack)
{
    GamepadDriver driver;
    startDriving(driver);
    const auto stopped = driver.read(reading(0, 1, true, true), true);
    EXPECT_TRUE(stopped.stop);
    EXPECT_FALSE(stopped.drive);
    EXPECT_FALSE(driver.read(reading(0, 1, true, true), true).stop); // held: one stop
    EXPECT_FALSE(driver.read(reading(0, 1, true, false), true).drive);
    driver.read(reading(0, 0, true), true);
    EXPECT_TRUE(driver.read(reading(0, 1, true), true).drive);
}

TEST(GamepadDriver, UnpluggedWhileDrivingStops)
{
    GamepadDriver driver;
    startDriving(driver);
    EXPECT_TRUE(driver.unplugged().stop);
    EXPECT_EQ(driver.state(), State::DeadManReleased);
    EXPECT_FALSE(driver.unplugged().stop);
}

TEST(GamepadDriver, NonsenseWithoutTheDeadManNeverDrives)
{
    GamepadDriver driver;
    std::mt19937 random(28);
    std::uniform_real_distribution<double> axis(-40000.0 / 32767, 40000.0 / 32767);
    std::bernoulli_distribution flicker(0.5);
    for (int i = 0; i < 10000; ++i) {
        const auto step = driver.read(reading(axis(random) * 1e3, axis(random), false, flicker(random)), true);
        ASSERT_FALSE(step.drive) << "reading " << i;
    }
}

TEST(GamepadDriver, AFlickeringDeadManWithTheStickPushedNeverDrives)
{
    GamepadDriver driver;
    for (int i = 0; i < 1000; ++i) {
        ASSERT_FALSE(driver.read(reading(0.3, 1, i % 2 == 0), true).drive) << "reading " << i;
    }
}
