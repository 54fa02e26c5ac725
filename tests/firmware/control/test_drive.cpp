// The 500 Hz speed ramp, which motor the regulator slows, motor trim.
#include <gtest/gtest.h>

#include "control_drive.h"

namespace {

class Drive : public ::testing::Test {
protected:
    void SetUp() override { control_drive_init(&d); }
    void ticks(int n, int16_t u = 0)
    {
        for (int i = 0; i < n; ++i) {
            control_drive_tick(&d, u);
        }
    }
    control_drive d;
};

TEST_F(Drive, RampsTowardTheDesiredSpeed)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 2);
    EXPECT_EQ(d.left.pwm, 2);
    ticks(9);
    EXPECT_EQ(d.current_speed, 20);
    ticks(40);
    EXPECT_EQ(d.current_speed, 100);
    ticks(10);
    EXPECT_EQ(d.current_speed, 100);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 100);
}

TEST_F(Drive, RampsDownAndStopsExactly)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 5, 0);
    ticks(3);
    EXPECT_EQ(d.current_speed, 5);
    control_drive_halt(&d);
    ticks(1);
    EXPECT_EQ(d.current_speed, 3);
    ticks(2);
    EXPECT_EQ(d.current_speed, 0);
    EXPECT_TRUE(control_drive_stopped(&d));
}

TEST_F(Drive, ChangingDirectionPassesThroughStandstill)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 10, 0);
    ticks(5);
    control_drive_request(&d, CONTROL_PATTERN_BACKWARD, 10, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 8);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_FORWARD);
    ticks(4);
    EXPECT_EQ(d.current_speed, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 2);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(d.right.direction, CONTROL_MOTOR_BACKWARD);
}

TEST_F(Drive, PositiveOutputSlowsTheLeftMotor)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 1);
    ticks(50);
    ticks(1, 30);
    EXPECT_EQ(d.left.pwm, 70);
    EXPECT_EQ(d.right.pwm, 100);
}

TEST_F(Drive, NegativeOutputSlowsTheRightMotor)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 1);
    ticks(50);
    ticks(1, -30);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 70);
}

TEST_F(Drive, UnregulatedDrivingIgnoresTheOutput)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(50, 30);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 100);
}

TEST_F(Drive, PositiveTrimSpeedsUpTheLeftMotor)
{
    d.trim = 5;
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(50);
    EXPECT_EQ(d.left.pwm, 105);
    EXPECT_EQ(d.right.pwm, 100);
}

TEST_F(Drive, NegativeTrimSpeedsUpTheRightMotor)
{
    d.trim = -5;
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(50);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 105);
}

TEST_F(Drive, TrimDoesNotMoveAStandingRobot)
{
    d.trim = -5;
    ticks(3);
    EXPECT_EQ(d.left.pwm, 0);
    EXPECT_EQ(d.right.pwm, 0);
}

TEST_F(Drive, TrimSaturatesAtFullPwm)
{
    d.trim = 20;
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 250, 0);
    ticks(200);
    EXPECT_EQ(d.left.pwm, 255);
}

TEST_F(Drive, RotationsRunTheMotorsOpposite)
{
    control_drive_request(&d, CONTROL_PATTERN_ROTATE_RIGHT, 60, 0);
    ticks(30);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_FORWARD);
    EXPECT_EQ(d.right.direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(d.left.pwm, 60);
    EXPECT_EQ(d.right.pwm, 60);
    control_drive_request(&d, CONTROL_PATTERN_ROTATE_LEFT, 60, 0);
    ticks(60);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(d.right.direction, CONTROL_MOTOR_FORWARD);
}

TEST_F(Drive, ForwardTurnsRunTheInnerMotorAtHalfSpeed)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD_LEFT, 100, 0);
    ticks(50);
    EXPECT_EQ(d.left.pwm, 50);
    EXPECT_EQ(d.right.pwm, 100);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD_RIGHT, 100, 0);
    ticks(150);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 50);
}

TEST_F(Drive, StopNowSkipsTheRamp)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(50);
    control_drive_stop_now(&d);
    EXPECT_EQ(d.left.pwm, 0);
    EXPECT_EQ(d.right.pwm, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 0);
}

} // namespace
