// Each field of a robot profile changes the world it should, measured on
// the world's true pose and on what the sensor unit would read.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/world.hpp"
#include "tests/firmware/sim/sim_test_mazes.hpp"

extern "C" {
#include "core/sensor/encoder_wiring.h"
#include "core/sensor/odometry.h"
#include "core/sensor/quadrature.h"
}

using namespace ronny::sim;
using ronny::sim::test::straightCorridor;

namespace {

constexpr double kStepS = 0.00025;

WorldOptions exactWorld(const RobotProfile &robot)
{
    WorldOptions options;
    options.robot = robot;
    options.irNoiseScale = 0.0;
    return options;
}

// What the sensor unit counts from the edges: each connector's ticks, signed
// by its quadrature rule, given to the wheel the firmware believes it is on
// (encoder_wiring.h), as firmware ticks of the left and right wheel.
struct FirmwareTicks {
    int wheel[2] = {0, 0};
    void add(const std::vector<EncoderEdge> &edges)
    {
        for (const EncoderEdge &edge : edges) {
            const int direction = quadrature_direction(edge.connector, edge.channelA, edge.channelB);
            wheel[sensor_encoder_wheel(edge.connector)] += direction;
        }
    }
    // The rotation the sensor unit reports (0x41's units; + counter-clockwise).
    double rotationUnits() const { return (wheel[1] - wheel[0]) * ODOMETRY_ROTATION_PER_TICK_256 / 256.0; }
};

// Turns in place clockwise at PWM 120 until the firmware's count says
// `units`, then returns how far the body truly turned (degrees).
double trueTurnForUnits(const RobotProfile &robot, double units)
{
    World world(straightCorridor(), 1, exactWorld(robot));
    const double start = world.pose().heading;
    world.setMotorPwm(Wheel::Left, 120);
    world.setMotorPwm(Wheel::Right, -120);
    FirmwareTicks ticks;
    std::vector<EncoderEdge> edges;
    for (int i = 0; i < 40000 && -ticks.rotationUnits() < units; ++i) {
        edges.clear();
        world.step(kStepS, edges);
        ticks.add(edges);
    }
    return std::remainder(world.pose().heading - start, 2.0 * kPi) * 180.0 / kPi;
}

} // namespace

TEST(RobotProfileWorld, A90UnitTurnIs90DegreesNominallyAnd77On2015Measured)
{
    RobotProfile nominal;
    EXPECT_NEAR(trueTurnForUnits(nominal, 90.0), 90.0, 0.7); // within a tick (0.64 unit)
    RobotProfile measured;
    measured.degreesPerRotationUnit = 0.857;
    const double turned = trueTurnForUnits(measured, 90.0);
    EXPECT_NEAR(turned, 77.1, 0.7);
    EXPECT_NEAR(turned / 90.0, 0.857, 0.01); // 14 % short
}

TEST(RobotProfileWorld, TheMotorLagIsTheProfiles)
{
    for (double lagS : {0.030, 0.040, 0.080}) {
        RobotProfile robot;
        robot.motorLagS = lagS;
        robot.motorMismatch = 0.0;
        World world(straightCorridor(), 1, exactWorld(robot));
        world.setMotorPwm(Wheel::Left, 255);
        std::vector<EncoderEdge> edges;
        for (int i = 0; i < static_cast<int>(std::lround(lagS / kStepS)); ++i)
            world.step(kStepS, edges);
        // One time constant after a step: 63 % of the top speed.
        EXPECT_NEAR(world.driveTrain().speedMmPerS(Wheel::Left) / robot.topSpeedMmPerS(Wheel::Left),
                    1.0 - std::exp(-1.0), 0.002)
            << lagS;
    }
}

TEST(RobotProfileWorld, TheMismatchAndTheWheelSizesSetEachWheelsSpeedAndTicks)
{
    RobotProfile robot;
    robot.motorMismatch = 0.10;
    robot.mmPerTick = {0.75, 0.70};
    World world(straightCorridor(), 1, exactWorld(robot));
    world.setMotorPwm(Wheel::Left, 100);
    world.setMotorPwm(Wheel::Right, 100);
    std::vector<EncoderEdge> edges;
    FirmwareTicks ticks;
    for (int i = 0; i < 2000; ++i) { // 0.5 s, inside the corridor
        edges.clear();
        world.step(kStepS, edges);
        ticks.add(edges);
    }
    const DriveTrain &drive = world.driveTrain();
    // 625 rpm of a 150-tick wheel: the wheel's size sets its speed, the mismatch its share.
    EXPECT_NEAR(drive.speedMmPerS(Wheel::Left), 625.0 / 60.0 * 150 * 0.75 * 1.05 * 100 / 255, 0.5);
    EXPECT_NEAR(drive.speedMmPerS(Wheel::Right), 625.0 / 60.0 * 150 * 0.70 * 0.95 * 100 / 255, 0.5);
    // Each wheel's ticks are its distance over its own size (the harness is
    // the one the firmware assumes, so its wheels are the world's).
    EXPECT_NEAR(ticks.wheel[SENSOR_WHEEL_LEFT], drive.travelledMm(Wheel::Left) / 0.75, 1.0);
    EXPECT_NEAR(ticks.wheel[SENSOR_WHEEL_RIGHT], drive.travelledMm(Wheel::Right) / 0.70, 1.0);
}

TEST(RobotProfileWorld, AStraightEncoderHarnessGivesTheFirmwareTheWheelsSwapped)
{
    RobotProfile straight;
    straight.encodersCrossed = false;
    const RobotProfile crossed;
    EXPECT_EQ(crossed.encoderOf(Wheel::Left), SENSOR_ENCODER_R);
    EXPECT_EQ(straight.encoderOf(Wheel::Left), SENSOR_ENCODER_L);
    // The firmware assumes the crossed harness: on a straight one its
    // rotation comes out the wrong way round.
    World world(straightCorridor(), 1, exactWorld(straight));
    world.setMotorPwm(Wheel::Left, 120);
    world.setMotorPwm(Wheel::Right, -120);
    std::vector<EncoderEdge> edges;
    FirmwareTicks ticks;
    for (int i = 0; i < 400; ++i) {
        edges.clear();
        world.step(kStepS, edges);
        ticks.add(edges);
    }
    EXPECT_GT(world.pose().heading, -kPi / 2 + 0.05); // clockwise (as drawn) in the world
    EXPECT_GT(ticks.rotationUnits(), 5.0);            // counter-clockwise to the firmware
}

TEST(RobotProfileWorld, IrSpreadMovesEachSensorOnTheNominalCurve)
{
    const RobotProfile nominal;
    RobotProfile spread;
    spread.irSpread[RONNY_IR_LEFT_FRONT] = {20.0, 1.0};
    spread.irSpread[RONNY_IR_RIGHT_REAR] = {0.0, 1.2};
    World plain(straightCorridor(), 1, exactWorld(nominal));
    World shifted(straightCorridor(), 1, exactWorld(spread));
    const IrAdcModel curve;
    const auto expected = [&](ronny_ir_sensor sensor, double mm) { return curve.adcFor(ir_model_of_sensor(sensor), mm); };
    const auto a = plain.irAdc(), b = shifted.irAdc();
    EXPECT_EQ(a[RONNY_IR_LEFT_FRONT], expected(RONNY_IR_LEFT_FRONT, 140.0));
    EXPECT_EQ(b[RONNY_IR_LEFT_FRONT], expected(RONNY_IR_LEFT_FRONT, 160.0)); // reads as 160 mm
    EXPECT_EQ(b[RONNY_IR_RIGHT_REAR], expected(RONNY_IR_RIGHT_REAR, 168.0)); // 1.2 x 140 mm
    EXPECT_NE(a[RONNY_IR_LEFT_FRONT], b[RONNY_IR_LEFT_FRONT]);
    EXPECT_EQ(a[RONNY_IR_LEFT_REAR], b[RONNY_IR_LEFT_REAR]);
    EXPECT_EQ(a[RONNY_IR_FRONT], b[RONNY_IR_FRONT]);
}

TEST(RobotProfileWorld, RightFrontOnAdc3SwapsTheTwoRightChannels)
{
    RobotProfile swapped;
    swapped.rightFrontOnAdc3 = true;
    swapped.irSpread[RONNY_IR_RIGHT_FRONT] = {-60.0, 1.0}; // tell the two sensors apart
    World world(straightCorridor(), 1, exactWorld(swapped));
    const auto bySensor = world.irAdc();
    const auto byChannel = world.irAdcChannels();
    EXPECT_NE(bySensor[RONNY_IR_RIGHT_FRONT], bySensor[RONNY_IR_RIGHT_REAR]);
    EXPECT_EQ(byChannel[3], bySensor[RONNY_IR_RIGHT_FRONT]);
    EXPECT_EQ(byChannel[2], bySensor[RONNY_IR_RIGHT_REAR]);
    EXPECT_EQ(byChannel[0], bySensor[RONNY_IR_LEFT_REAR]);
    EXPECT_EQ(byChannel[4], bySensor[RONNY_IR_FRONT]);

    World nominal(straightCorridor(), 1, exactWorld(RobotProfile{}));
    const auto nominalBySensor = nominal.irAdc();
    EXPECT_EQ(nominal.irAdcChannels(), nominalBySensor);
}
