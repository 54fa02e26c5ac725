// The 500 Hz speed ramp, which motor the regulator slows, motor trim.
#include <gtest/gtest.h>

#include <cmath>

#include "core/control/control_drive.h"

namespace {

class Drive : public ::testing::Test {
protected:
    // A neutral drive: no trim, so the PWM figures are the pattern's own.
    void SetUp() override
    {
        control_drive_init(&d);
        d.trim = 0;
    }
    void ticks(int n, int16_t u = 0)
    {
        for (int i = 0; i < n; ++i) {
            control_drive_tick(&d, u);
        }
    }
    control_drive d;
};

// 5 PWM per 2 ms tick, as in 2015: 0 -> 135 in 27 ticks (54 ms).
TEST_F(Drive, RampsTowardTheDesiredSpeed)
{
    EXPECT_EQ(CONTROL_RAMP_STEP, 5u);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 135, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 5);
    EXPECT_EQ(d.left.pwm, 5);
    ticks(9);
    EXPECT_EQ(d.current_speed, 50);
    ticks(16);
    EXPECT_EQ(d.current_speed, 130);
    ticks(1);
    EXPECT_EQ(d.current_speed, 135);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(7);
    EXPECT_EQ(d.current_speed, 100);
    ticks(10);
    EXPECT_EQ(d.current_speed, 100);
    EXPECT_EQ(d.left.pwm, 100);
    EXPECT_EQ(d.right.pwm, 100);
}

TEST_F(Drive, RampsDownAndStopsExactly)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 12, 0);
    ticks(3);
    EXPECT_EQ(d.current_speed, 12); // 5, 10, 12
    control_drive_halt(&d);
    ticks(1);
    EXPECT_EQ(d.current_speed, 7);
    ticks(2);
    EXPECT_EQ(d.current_speed, 0); // 2, then 0 exactly
    EXPECT_TRUE(control_drive_stopped(&d));
}

TEST_F(Drive, ChangingDirectionPassesThroughStandstill)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 20, 0);
    ticks(5);
    control_drive_request(&d, CONTROL_PATTERN_BACKWARD, 20, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 15);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_FORWARD);
    ticks(3);
    EXPECT_EQ(d.current_speed, 0);
    ticks(1);
    EXPECT_EQ(d.current_speed, 5);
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

TEST(DriveTrim, DefaultIsWhatThe2015RobotDroveWith)
{
    control_drive d;
    control_drive_init(&d);
    EXPECT_EQ(d.trim, 4);
    // +4 at PWM 135: left +2, right -2 (2015's -5 through its signed-byte defect).
    EXPECT_EQ(control_drive_trim_pwm(d.trim * 256, 135), 2);
}

// floor(t v / 256): the formula the 2015 code meant, with v unsigned.
TEST(DriveTrim, IsTrimTimesSpeedOver256RoundedDown)
{
    EXPECT_EQ(control_drive_trim_pwm(-5 * 256, 135), -3); // -2.64
    EXPECT_EQ(control_drive_trim_pwm(5 * 256, 135), 2);   // 2.64
    EXPECT_EQ(control_drive_trim_pwm(-5 * 256, 200), -4); // -3.91: no sign flip above 127
    EXPECT_EQ(control_drive_trim_pwm(127 * 256, 255), 126);
    EXPECT_EQ(control_drive_trim_pwm(-128 * 256, 255), -128);
    EXPECT_EQ(control_drive_trim_pwm(0, 255), 0);
    EXPECT_EQ(control_drive_trim_pwm(-1, 255), -1); // a learned 1/256: floor
}

TEST_F(Drive, PositiveTrimSpeedsUpTheLeftMotorAndSlowsTheRight)
{
    d.trim = 5;
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    ticks(50);
    EXPECT_EQ(d.left.pwm, 101); // floor(500 / 256) = 1
    EXPECT_EQ(d.right.pwm, 99);
}

TEST_F(Drive, NegativeTrimSpeedsUpTheRightMotorAndSlowsTheLeft)
{
    d.trim = -5;
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 136, 0);
    ticks(100);
    EXPECT_EQ(d.left.pwm, 133); // floor(-680 / 256) = -3
    EXPECT_EQ(d.right.pwm, 139);
}

TEST_F(Drive, LearnedTrimAddsToTheTrim)
{
    d.trim = -5;
    d.learned_trim_256 = 2 * 256; // -3 in all
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 200, 0);
    ticks(100);
    EXPECT_EQ(d.left.pwm, 197); // floor(-600 / 256) = -3
    EXPECT_EQ(d.right.pwm, 203);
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
    d.trim = 60;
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

// The brake constants are the formulas of control_drive.h, evaluated.
TEST(DriveBrakeConstants, FollowFromTheMotorTimeConstantAndTheBrakeTime)
{
    const double tau = CONTROL_MOTOR_TIME_CONSTANT_MS;
    EXPECT_NEAR(CONTROL_MOTOR_LAG_KEEP_65536, 65536.0 * std::exp(-(CONTROL_DRIVE_TICK_MS / tau)), 0.5);
    EXPECT_NEAR(CONTROL_BRAKE_PWM_PER_1024, 1024.0 / (std::exp(CONTROL_BRAKE_MS / tau) - 1.0), 0.5);
    EXPECT_EQ(CONTROL_BRAKE_MS % CONTROL_DRIVE_TICK_MS, 0u);
    // Long enough that the reverse PWM never exceeds the speed it stops.
    EXPECT_LE(CONTROL_BRAKE_PWM_PER_1024, 1024);
    EXPECT_GE(CONTROL_BRAKE_MS, tau * std::log(2.0));
}

// A first-order motor with the lag the drive assumes, but its own gain
// (PWM 255 = 1000 mm/s times gain), advanced exactly over each 2 ms tick.
class LaggingMotor {
public:
    explicit LaggingMotor(double gain) : gain_(gain) {}
    void run(const control_motor_output &output)
    {
        const double pwm = output.direction == CONTROL_MOTOR_BACKWARD ? -output.pwm : output.pwm;
        const double target = 1000.0 * gain_ * pwm / 255.0;
        const double keep = std::exp(-(double)CONTROL_DRIVE_TICK_MS / CONTROL_MOTOR_TIME_CONSTANT_MS);
        speed_ = target + (speed_ - target) * keep;
    }
    double speed() const { return speed_; }

private:
    double gain_;
    double speed_ = 0.0;
};

class DriveBrake : public Drive {
protected:
    // A tick of the drive, then both motors run 2 ms on its output.
    void tickMotors()
    {
        control_drive_tick(&d, 0);
        left.run(d.left);
        right.run(d.right);
    }
    LaggingMotor left{1.03};
    LaggingMotor right{0.97};
};

TEST_F(DriveBrake, ReversePulseForTheBrakeTimeThenZero)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 140, 0);
    for (int i = 0; i < 500; ++i) { // one second: the motors reach full speed
        tickMotors();
    }
    ASSERT_EQ(d.left.pwm, 140);
    ASSERT_NEAR(left.speed(), 1030.0 * 140 / 255, 0.5);

    control_drive_brake(&d);
    EXPECT_FALSE(control_drive_stopped(&d));
    int reverseTicks = 0;
    for (int i = 0; i < 100; ++i) {
        control_drive_tick(&d, 0);
        if (d.left.pwm > 0 || d.right.pwm > 0) {
            // Every pulse tick reverses both motors, never harder than they ran.
            ASSERT_EQ(i, reverseTicks) << "a second pulse after PWM 0";
            EXPECT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD);
            EXPECT_EQ(d.right.direction, CONTROL_MOTOR_BACKWARD);
            EXPECT_LE(d.left.pwm, 140);
            EXPECT_GE(d.left.pwm, 130);
            ++reverseTicks;
        }
        left.run(d.left);
        right.run(d.right);
        if (i == static_cast<int>(CONTROL_BRAKE_TICKS) - 1) {
            // The end of the pulse: at rest, not driving backwards.
            EXPECT_NEAR(left.speed(), 0.0, 2.0);
            EXPECT_NEAR(right.speed(), 0.0, 2.0);
        }
    }
    EXPECT_EQ(reverseTicks * CONTROL_DRIVE_TICK_MS, CONTROL_BRAKE_MS);
    EXPECT_EQ(d.left.pwm, 0);
    EXPECT_EQ(d.right.pwm, 0);
    EXPECT_TRUE(control_drive_stopped(&d));
    EXPECT_NEAR(left.speed(), 0.0, 2.0);
    EXPECT_NEAR(right.speed(), 0.0, 2.0);
}

TEST_F(DriveBrake, WhileStillAcceleratingThePulseIsSmallerAndNeverDrivesBackward)
{
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 140, 0);
    for (int i = 0; i < 40; ++i) { // 80 ms: the PWM is up, the motors lag
        tickMotors();
    }
    ASSERT_EQ(d.left.pwm, 140);
    ASSERT_LT(left.speed(), 0.85 * 1030.0 * 140 / 255);
    control_drive_brake(&d);
    EXPECT_LT(d.left.pwm, 125);
    for (unsigned i = 0; i < CONTROL_BRAKE_TICKS + 50; ++i) {
        tickMotors();
        EXPECT_GT(left.speed(), -3.0) << "driving backwards " << i * 2 << " ms into the brake";
        EXPECT_GT(right.speed(), -3.0);
    }
    EXPECT_NEAR(left.speed(), 0.0, 2.0);
    EXPECT_EQ(d.left.pwm, 0);
}

TEST_F(DriveBrake, RotationBrakesEachMotorAgainstItsOwnDirection)
{
    control_drive_request(&d, CONTROL_PATTERN_ROTATE_RIGHT, 90, 0);
    for (int i = 0; i < 300; ++i) {
        tickMotors();
    }
    control_drive_brake(&d);
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD);
    EXPECT_EQ(d.right.direction, CONTROL_MOTOR_FORWARD);
    EXPECT_GT(d.left.pwm, 80);
    EXPECT_GT(d.right.pwm, 80);
    for (unsigned i = 0; i < CONTROL_BRAKE_TICKS; ++i) {
        tickMotors();
    }
    EXPECT_NEAR(left.speed(), 0.0, 2.0);
    EXPECT_NEAR(right.speed(), 0.0, 2.0);
    tickMotors();
    EXPECT_EQ(d.left.pwm, 0);
    EXPECT_EQ(d.right.pwm, 0);
}

TEST_F(DriveBrake, FromStandstillThereIsNoPulseAndANewRequestCancelsIt)
{
    control_drive_brake(&d);
    EXPECT_EQ(d.left.pwm, 0);
    EXPECT_EQ(d.right.pwm, 0);

    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    for (int i = 0; i < 200; ++i) {
        tickMotors();
    }
    control_drive_brake(&d);
    tickMotors();
    ASSERT_EQ(d.left.direction, CONTROL_MOTOR_BACKWARD);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 100, 0);
    tickMotors();
    EXPECT_EQ(d.left.direction, CONTROL_MOTOR_FORWARD);
    EXPECT_EQ(d.left.pwm, CONTROL_RAMP_STEP); // ramping up again from v = 0
}

} // namespace
