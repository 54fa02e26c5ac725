// Manual mode: PC drive commands, the stop and the 150 ms dead-man.
#include <gtest/gtest.h>

#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;

namespace {

class Manual : public ::testing::Test {
protected:
    void SetUp() override { control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now); }
    bool driving() const
    {
        control_motor_output l = control_left_motor(&f.unit);
        control_motor_output r = control_right_motor(&f.unit);
        return l.pwm > 0 || r.pwm > 0;
    }
    bool drivingForward() const
    {
        control_motor_output l = control_left_motor(&f.unit);
        control_motor_output r = control_right_motor(&f.unit);
        return (l.pwm > 0 && l.direction == CONTROL_MOTOR_FORWARD) ||
               (r.pwm > 0 && r.direction == CONTROL_MOTOR_FORWARD);
    }
    // An autonomous mission under way: the robot entering the maze.
    void startMission()
    {
        control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
        control_start_button(&f.unit, f.now);
        f.ticks(100);
        ASSERT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
        ASSERT_TRUE(driving());
    }
    Fixture f;
};

TEST_F(Manual, ForwardCommandDrivesBothMotorsForward)
{
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(100);
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_FORWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_FORWARD);
    // 100 ticks = 200 ms: the dead-man stopped it after 150 ms.
    EXPECT_FALSE(driving());
}

TEST_F(Manual, BrakesAt150MsOfTheLastCommandNotBeforeAndEndsAtZero)
{
    f.command(RONNY_HDR_DRIVE_FORWARD); // at t = 0
    const uint32_t sent = f.now;
    while (f.now - sent < 148) {
        f.ticks(1);
        ASSERT_TRUE(drivingForward()) << "stopped early at " << f.now - sent << " ms";
    }
    const uint8_t forwardPwm = control_left_motor(&f.unit).pwm;
    f.ticks(1); // t = 150: the dead-man, no ramp: the active brake at once
    EXPECT_EQ(f.now - sent, 150u);
    EXPECT_FALSE(drivingForward());
    // A reverse pulse on both motors, never harder than they drove.
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_GT(control_left_motor(&f.unit).pwm, 0);
    EXPECT_LT(control_left_motor(&f.unit).pwm, forwardPwm);
    // It lasts CONTROL_BRAKE_MS, then both motors are at 0 for good.
    while (f.now - sent < 150 + CONTROL_BRAKE_MS - 2) {
        f.ticks(1);
        ASSERT_TRUE(driving()) << "the brake ended early at " << f.now - sent << " ms";
        ASSERT_FALSE(drivingForward());
    }
    f.ticks(1);
    EXPECT_EQ(f.now - sent, 150 + CONTROL_BRAKE_MS);
    EXPECT_EQ(control_left_motor(&f.unit).pwm, 0);
    EXPECT_EQ(control_right_motor(&f.unit).pwm, 0);
    ASSERT_FALSE(f.rec.motors.empty());
    EXPECT_EQ(f.rec.motors.back().leftPwm, 0);
    EXPECT_EQ(f.rec.motors.back().rightPwm, 0);
    f.ticks(500);
    EXPECT_FALSE(driving());
}

TEST_F(Manual, RepeatedCommandsKeepItDriving)
{
    for (int i = 0; i < 20; ++i) { // 20 Hz for one second
        f.command(RONNY_HDR_DRIVE_FORWARD);
        f.ticks(25);
        ASSERT_TRUE(drivingForward());
    }
    f.ticks(75); // 150 ms after the last command: braking
    EXPECT_FALSE(drivingForward());
    f.ticks(CONTROL_BRAKE_TICKS);
    EXPECT_FALSE(driving());
}

TEST_F(Manual, ACommandDuringTheBrakeDrivesAgain)
{
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(80); // braking since t = 150
    ASSERT_FALSE(drivingForward());
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(1);
    EXPECT_TRUE(drivingForward());
}

TEST_F(Manual, StopBrakesAtOnceNotAfterTheDeadMan)
{
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(20); // 40 ms: driving, far from the 150 ms dead-man
    ASSERT_TRUE(drivingForward());
    const uint8_t forwardPwm = control_left_motor(&f.unit).pwm;
    f.command(RONNY_HDR_STOP);
    f.ticks(1);
    // The active brake of the dead-man, 110 ms before it would have come.
    EXPECT_FALSE(drivingForward());
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_GT(control_left_motor(&f.unit).pwm, 0);
    EXPECT_LT(control_left_motor(&f.unit).pwm, forwardPwm);
    f.ticks(CONTROL_BRAKE_TICKS);
    EXPECT_EQ(control_left_motor(&f.unit).pwm, 0);
    EXPECT_EQ(control_right_motor(&f.unit).pwm, 0);
    f.ticks(200); // the dead-man has nothing left to do
    EXPECT_FALSE(driving());
}

TEST_F(Manual, StopWhileStandingStillDoesNotMoveAndTheNextCommandDrives)
{
    f.command(RONNY_HDR_STOP);
    f.ticks(5);
    EXPECT_FALSE(driving());
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(5);
    EXPECT_TRUE(drivingForward());
}

TEST_F(Manual, StopIsIgnoredInAutonomousMode)
{
    startMission();
    f.command(RONNY_HDR_STOP);
    f.ticks(5);
    EXPECT_TRUE(driving());
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_ENTER_MAZE);
}

TEST_F(Manual, RotateRightRunsTheMotorsOpposite)
{
    f.command(RONNY_HDR_TURN_RIGHT);
    f.ticks(20);
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_FORWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_GT(control_left_motor(&f.unit).pwm, 0);
}

TEST_F(Manual, RotateLeftAndBackward)
{
    f.command(RONNY_HDR_TURN_LEFT);
    f.ticks(20);
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_FORWARD);
    f.ticks(100);
    f.command(RONNY_HDR_DRIVE_BACKWARD);
    f.ticks(20);
    EXPECT_EQ(control_left_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(control_right_motor(&f.unit).direction, CONTROL_MOTOR_BACKWARD);
}

TEST_F(Manual, ForwardLeftAndRightSlowTheInnerWheel)
{
    f.command(RONNY_HDR_DRIVE_FORWARD_LEFT);
    f.ticks(70);
    EXPECT_LT(control_left_motor(&f.unit).pwm, control_right_motor(&f.unit).pwm);
    f.ticks(100);
    f.command(RONNY_HDR_DRIVE_FORWARD_RIGHT);
    f.ticks(70);
    EXPECT_GT(control_left_motor(&f.unit).pwm, control_right_motor(&f.unit).pwm);
}

TEST_F(Manual, DriveCommandsAreIgnoredInAutonomousMode)
{
    control_mode_switch(&f.unit, CONTROL_MODE_AUTONOMOUS, f.now);
    f.command(RONNY_HDR_DRIVE_FORWARD);
    f.ticks(20);
    EXPECT_FALSE(driving());
}

TEST_F(Manual, SwitchingToManualStopsARunningMission)
{
    startMission();
    control_mode_switch(&f.unit, CONTROL_MODE_MANUAL, f.now);
    EXPECT_FALSE(driving());
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_IDLE);
    f.ticks(10);
    EXPECT_FALSE(driving());
}

TEST_F(Manual, StartButtonDoesNothingInManualMode)
{
    control_start_button(&f.unit, f.now);
    EXPECT_EQ(control_state(&f.unit), CONTROL_MISSION_IDLE);
}

} // namespace
