#include <gtest/gtest.h>

#include <cmath>

#include "sim/drive_train.hpp"
#include "sim/robot_geometry.hpp"

extern "C" {
#include "core/sensor/encoder_wiring.h"
#include "core/sensor/quadrature.h"
}

using namespace ronny::sim;

TEST(DriveTrain, FullPwmReachesAboutOneMetrePerSecondThroughALag)
{
    DriveTrain drive(0.0);
    drive.setPwm(Wheel::Left, 255);
    drive.accelerate(kMotorTimeConstantS);
    EXPECT_NEAR(drive.speedMmPerS(Wheel::Left), kTopSpeedMmPerS * (1 - std::exp(-1.0)), 1.0);
    for (int i = 0; i < 100; ++i)
        drive.accelerate(0.01);
    EXPECT_NEAR(drive.speedMmPerS(Wheel::Left), 1099.0, 5.0); // 625 rpm, 105.5 mm a turn
    EXPECT_EQ(drive.speedMmPerS(Wheel::Right), 0.0);
}

TEST(DriveTrain, TheLagDoesNotDependOnTheStepSize)
{
    DriveTrain coarse(0.0), fine(0.0);
    coarse.setPwm(Wheel::Right, -120);
    fine.setPwm(Wheel::Right, -120);
    coarse.accelerate(0.1);
    for (int i = 0; i < 400; ++i)
        fine.accelerate(0.00025);
    EXPECT_NEAR(coarse.speedMmPerS(Wheel::Right), fine.speedMmPerS(Wheel::Right), 1e-6);
    EXPECT_LT(coarse.speedMmPerS(Wheel::Right), 0.0);
}

TEST(DriveTrain, MismatchMakesTheLeftMotorFaster)
{
    DriveTrain drive(0.04);
    drive.setPwm(Wheel::Left, 100);
    drive.setPwm(Wheel::Right, 100);
    drive.accelerate(10.0);
    EXPECT_NEAR(drive.speedMmPerS(Wheel::Left) / drive.speedMmPerS(Wheel::Right), 1.02 / 0.98, 1e-9);
}

TEST(DriveTrain, PwmIsClamped)
{
    DriveTrain drive(0.0);
    drive.setPwm(Wheel::Left, 999);
    drive.setPwm(Wheel::Right, -999);
    EXPECT_EQ(drive.pwm(Wheel::Left), 255);
    EXPECT_EQ(drive.pwm(Wheel::Right), -255);
}

TEST(DriveTrain, OneWheelRevolutionGives150EdgesTheFirmwareReadsAsForward)
{
    DriveTrain drive(0.0);
    std::vector<EncoderEdge> edges;
    for (int i = 0; i < 1000; ++i)
        drive.roll(kWheelCircumferenceMm / 1000.0, kWheelCircumferenceMm / 1000.0, edges);
    int left = 0, right = 0;
    for (const EncoderEdge &edge : edges) {
        EXPECT_EQ(quadrature_direction(edge.connector, edge.channelA, edge.channelB), 1);
        (edge.wheel == Wheel::Left ? left : right)++;
    }
    // 150 per revolution; the last may fall on the floating-point edge.
    EXPECT_NEAR(left, 150, 1);
    EXPECT_NEAR(right, 150, 1);
}

TEST(DriveTrain, BackwardEdgesReadAsBackwardAndCountTheSame)
{
    DriveTrain drive(0.0);
    std::vector<EncoderEdge> edges;
    drive.roll(50 * kMmPerTick + 0.1, 0.0, edges);
    edges.clear();
    for (int i = 0; i < 100; ++i)
        drive.roll(-20 * kMmPerTick / 100.0, 20 * kMmPerTick / 100.0, edges);
    int backward = 0, forward = 0;
    for (const EncoderEdge &edge : edges) {
        const int8_t direction = quadrature_direction(edge.connector, edge.channelA, edge.channelB);
        if (edge.wheel == Wheel::Left) {
            EXPECT_EQ(direction, -1);
            ++backward;
        } else {
            EXPECT_EQ(direction, 1);
            ++forward;
        }
    }
    EXPECT_NEAR(backward, 20, 1);
    EXPECT_NEAR(forward, 20, 1);
}

// The harness of the 2015 robot: the left wheel's encoder is on WHEEL_ENC_R
// and the right wheel's on WHEEL_ENC_L, each with its own sense of B.
TEST(DriveTrain, EncodersAreWiredCrossedAsOnTheRobot)
{
    DriveTrain drive(0.0);
    std::vector<EncoderEdge> edges;
    drive.roll(3 * kMmPerTick + 0.01, 0.0, edges);
    ASSERT_EQ(edges.size(), 3u);
    EXPECT_EQ(edges[0].connector, SENSOR_ENCODER_R);
    EXPECT_TRUE(edges[0].channelB); // forward on WHEEL_ENC_R: B high
    edges.clear();
    drive.roll(0.0, 3 * kMmPerTick + 0.01, edges);
    ASSERT_EQ(edges.size(), 3u);
    EXPECT_EQ(edges[0].connector, SENSOR_ENCODER_L);
    EXPECT_FALSE(edges[0].channelB); // forward on WHEEL_ENC_L: B low
}

// The wheels are those the odometry scales describe: 180/256 mm of wheel
// travel per tick and a 62.5 mm track.
TEST(DriveTrain, GeometryFollowsTheOdometryScales)
{
    EXPECT_DOUBLE_EQ(kMmPerTick, 0.703125);
    EXPECT_NEAR(kWheelCircumferenceMm / kPi, 33.57, 0.01);
    EXPECT_NEAR(kWheelTrackMm, 62.50, 0.01);
}

namespace {
// Net ticks of the left wheel for rolling `ticks` forward and back again.
int netTicksForwardAndBack(double ticks)
{
    DriveTrain drive(0.0);
    std::vector<EncoderEdge> edges;
    const int steps = 40;
    for (int i = 0; i < steps; ++i)
        drive.roll(ticks * kMmPerTick / steps, 0.0, edges);
    for (int i = 0; i < steps; ++i)
        drive.roll(-ticks * kMmPerTick / steps, 0.0, edges);
    int net = 0;
    for (const EncoderEdge &edge : edges)
        net += edge.forward ? 1 : -1;
    return net;
}
} // namespace

TEST(DriveTrain, OnlyRisingEdgesCountLikeTheChipsInterrupt)
{
    // Channel A rises at whole ticks going forward and at half ticks going
    // backward, so turning back before a half tick nets zero and turning
    // back after it counts the half-tick edge once more (as the real
    // single-edge decoder does).
    EXPECT_EQ(netTicksForwardAndBack(71.2), 0);
    EXPECT_EQ(netTicksForwardAndBack(71.8), -1);
}
