#include <gtest/gtest.h>

#include <cmath>

#include "sim/robot_geometry.hpp"
#include "sim/world.hpp"
#include "tests/firmware/sim/sim_test_mazes.hpp"

extern "C" {
#include "core/sensor/ir_distance.h"
}

using namespace ronny::sim;
using ronny::sim::test::straightCorridor;

namespace {

void drive(World &world, int leftPwm, int rightPwm, double seconds)
{
    std::vector<EncoderEdge> edges;
    world.setMotorPwm(Wheel::Left, leftPwm);
    world.setMotorPwm(Wheel::Right, rightPwm);
    for (int i = 0; i < static_cast<int>(seconds / 0.00025); ++i) {
        edges.clear();
        world.step(0.00025, edges);
    }
}

} // namespace

TEST(World, StartsInTheStartAreaFacingTheEntrance)
{
    World world(straightCorridor(), 1);
    EXPECT_EQ(world.square(), (Square{6, 1}));
    EXPECT_NEAR(world.pose().position.x, 600.0, 1e-9);
    EXPECT_NEAR(world.pose().position.y, 2600.0, 1e-9);
    EXPECT_NEAR(world.pose().heading, -kPi / 2, 1e-9); // file north
    EXPECT_EQ(world.collisions(), 0);
}

TEST(World, SideSensorsRead140mmWhenCentred)
{
    World world(straightCorridor(), 1);
    EXPECT_NEAR(world.trueDistanceMm(RONNY_IR_LEFT_REAR), 140.0, 1e-6);
    EXPECT_NEAR(world.trueDistanceMm(RONNY_IR_LEFT_FRONT), 140.0, 1e-6);
    EXPECT_NEAR(world.trueDistanceMm(RONNY_IR_RIGHT_FRONT), 140.0, 1e-6);
    EXPECT_NEAR(world.trueDistanceMm(RONNY_IR_RIGHT_REAR), 140.0, 1e-6);
    // Front: from 30 mm behind the axle at the start area's centre to the
    // far wall, six squares and a half ahead.
    EXPECT_NEAR(world.trueDistanceMm(RONNY_IR_FRONT), 6 * 400.0 + 200.0 + 30.0, 1e-6);
}

TEST(World, DrivingStraightIntoTheEndWallIsOneCollisionAndStops)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    drive(world, 200, 200, 5.0);
    EXPECT_EQ(world.collisions(), 1);
    EXPECT_TRUE(world.inContact());
    // Stopped against the wall at the goal's far side (y = 0).
    EXPECT_NEAR(world.pose().position.y, kBodyRadiusMm, 3.0);
    EXPECT_NEAR(world.speedMmPerS(), 0.0, 40.0); // restarts from standstill every step
    const double stuck = world.pose().position.y;
    drive(world, 200, 200, 1.0);
    EXPECT_NEAR(world.pose().position.y, stuck, 1e-9);
    EXPECT_EQ(world.collisions(), 1);
}

TEST(World, BackingAwayEndsTheContactAndANewHitCountsAgain)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    drive(world, 200, 200, 5.0);
    drive(world, -100, -100, 0.5);
    EXPECT_FALSE(world.inContact());
    drive(world, 150, 150, 2.0);
    EXPECT_EQ(world.collisions(), 2);
}

TEST(World, MotorMismatchMakesTheRobotCurveRight)
{
    World world(straightCorridor(), 1, {0.05, 1.0});
    drive(world, 80, 80, 0.5);
    // Left faster: clockwise as drawn, the heading grows from -90 degrees.
    EXPECT_GT(world.pose().heading, -kPi / 2 + 0.01);
}

TEST(World, RotatingInPlaceKeepsThePosition)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    drive(world, 100, -100, 0.3);
    EXPECT_NEAR(world.pose().position.x, 600.0, 1e-6);
    EXPECT_NEAR(world.pose().position.y, 2600.0, 1e-6);
    EXPECT_GT(world.pose().heading, -kPi / 2 + 0.5);
    EXPECT_EQ(world.collisions(), 0);
}

TEST(World, NoiselessIrReadingsConvertBackToTheTrueDistance)
{
    World world(straightCorridor(), 1, {0.0, 0.0});
    const auto adc = world.irAdc();
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(ir_distance_mm(IR_MODEL_SHORT, adc[static_cast<size_t>(i)]), 140, 1) << "sensor " << i;
}

// Readings spread by about half the accuracy 2015 system section 7.1 states
// (ir_adc_model.hpp).
TEST(World, IrNoiseHasAboutTheStatedAccuracy)
{
    World world(straightCorridor(), 7);
    double sum = 0, squares = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        const double mm = ir_distance_mm(IR_MODEL_SHORT, world.irAdc()[1]);
        sum += mm;
        squares += mm * mm;
    }
    const double mean = sum / n;
    const double sigma = std::sqrt(squares / n - mean * mean);
    EXPECT_NEAR(mean, 140.0, 0.5);
    EXPECT_GT(sigma, 1.5);
    EXPECT_LT(sigma, 4.0);
}

TEST(World, TheComparatorSeesTheEntranceTape)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    EXPECT_FALSE(world.onTape());
    EXPECT_FALSE(world.comparatorAboveReference());
    // The tape lies across the entrance, 200 mm ahead; 100 mm/s gets there in about 2 s.
    bool sawTape = false;
    std::vector<EncoderEdge> edges;
    world.setMotorPwm(Wheel::Left, 25);
    world.setMotorPwm(Wheel::Right, 25);
    for (int i = 0; i < 12000 && !sawTape; ++i) {
        world.step(0.00025, edges);
        sawTape = world.comparatorAboveReference();
    }
    ASSERT_TRUE(sawTape);
    EXPECT_NEAR(world.pose().position.y, 2400.0, kTapeWidthMm / 2 + 1.0);
    EXPECT_GT(world.reflectanceAdc(), 700);
}

TEST(World, ARaisedReferenceHidesTheTapeAfterTheFilterSettles)
{
    World world(straightCorridor(), 1);
    world.setReferenceDuty(250);
    std::vector<EncoderEdge> edges;
    for (int i = 0; i < 20000; ++i) // 5 s: ten filter time constants
        world.step(0.00025, edges);
    EXPECT_FALSE(world.comparatorAboveReference());
}

TEST(World, ThePackageIsLoadedInTheStartAreaAndLiesWhereTheClawOpens)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    world.setClawOpen(true);
    EXPECT_EQ(world.package().place(), PackagePlace::StartArea); // nothing to drop yet
    world.setClawOpen(false);
    EXPECT_EQ(world.package().place(), PackagePlace::InClaw);
    drive(world, 100, 100, 1.5);
    const Point claw = world.clawPoint();
    world.setClawOpen(true);
    EXPECT_EQ(world.package().place(), PackagePlace::OnFloor);
    EXPECT_NEAR(world.package().position().y, claw.y, 1e-9);
    EXPECT_EQ(world.package().drops(), 1);
}

TEST(World, TheClawOutsideTheStartAreaLoadsNothing)
{
    World world(straightCorridor(), 1, {0.0, 1.0});
    drive(world, 150, 150, 1.5);
    world.setClawOpen(true);
    world.setClawOpen(false);
    EXPECT_EQ(world.package().place(), PackagePlace::StartArea);
}
