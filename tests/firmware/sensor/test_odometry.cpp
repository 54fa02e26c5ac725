#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "odometry.h"

namespace {

// Exact geometry, independent of the fixed-point constants.
const double kWheelMmPerTick = M_PI * ODOMETRY_WHEEL_DIAMETER_MM / ODOMETRY_TICKS_PER_REVOLUTION;
const double kDegPerTickDifference =
    kWheelMmPerTick / ODOMETRY_WHEEL_TRACK_MM * 180.0 / M_PI;
const double kOne256 = 1.0 / 256.0;

class OdometryTest : public ::testing::Test {
protected:
    void SetUp() override { odometry_init(&odo); }

    // One tick; if a message is due, takes it and adds it to the sums.
    void tick(sensor_wheel wheel, int8_t direction)
    {
        if (wheel == SENSOR_WHEEL_LEFT) {
            left_ticks += direction;
        } else {
            right_ticks += direction;
        }
        if (odometry_tick(&odo, wheel, direction)) {
            int8_t distance = 0;
            int8_t rotation = 0;
            odometry_take(&odo, &distance, &rotation);
            sent_distance += distance;
            sent_rotation += rotation;
            messages++;
        }
    }

    double exact_distance() const { return (left_ticks + right_ticks) * kWheelMmPerTick / 2.0; }
    double exact_rotation() const { return (left_ticks - right_ticks) * kDegPerTickDifference; }
    double carried_distance() const { return odometry_pending_distance_256(&odo) * kOne256; }
    double carried_rotation() const { return odometry_pending_rotation_256(&odo) * kOne256; }

    odometry odo{};
    long left_ticks = 0;
    long right_ticks = 0;
    long sent_distance = 0;
    long sent_rotation = 0;
    long messages = 0;
};

TEST_F(OdometryTest, MessageAfterFiveTicksOfEitherWheel)
{
    for (int i = 0; i < 4; i++) {
        EXPECT_FALSE(odometry_tick(&odo, SENSOR_WHEEL_LEFT, 1));
        EXPECT_FALSE(odometry_tick(&odo, SENSOR_WHEEL_RIGHT, -1));
    }
    EXPECT_TRUE(odometry_tick(&odo, SENSOR_WHEEL_RIGHT, -1));
    EXPECT_TRUE(odometry_message_due(&odo));
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_FALSE(odometry_message_due(&odo));
    EXPECT_FALSE(odometry_tick(&odo, SENSOR_WHEEL_LEFT, 1));
}

TEST_F(OdometryTest, FirstMessageOfAStraightRun)
{
    // L R L R L R L R L: the fifth left tick makes the message due.
    for (int i = 0; i < 4; i++) {
        tick(SENSOR_WHEEL_LEFT, 1);
        tick(SENSOR_WHEEL_RIGHT, 1);
    }
    tick(SENSOR_WHEEL_LEFT, 1);
    ASSERT_EQ(messages, 1);
    EXPECT_EQ(sent_distance, 3); // 9 ticks * 0.3351 mm = 3.016 mm
    EXPECT_EQ(sent_rotation, 0); // 1 tick difference = 0.55 degrees
    EXPECT_NEAR(carried_distance(), exact_distance() - 3, kOne256);
}

// The remainder carry keeps 1000 messages within 1/256 mm of the truth.
TEST_F(OdometryTest, ThousandMessagesSumToTheExactDistance)
{
    while (messages < 1000) {
        tick(SENSOR_WHEEL_LEFT, 1);
        tick(SENSOR_WHEEL_RIGHT, 1);
    }
    EXPECT_NEAR(sent_distance + carried_distance(), exact_distance(), kOne256);
    // What was sent lags the truth by less than one whole millimetre.
    EXPECT_GE(exact_distance() - sent_distance, -kOne256);
    EXPECT_LT(exact_distance() - sent_distance, 1.0);
    // Each message covers 9 ticks = 3.016 mm: dropping the remainder would
    // send 3 mm each and end up 16 mm short.
    EXPECT_GT(exact_distance() - 1000 * 3, 15.0);
}

TEST_F(OdometryTest, RotationInPlaceSumsExactly)
{
    // Left forward, right backward: turning right, positive degrees.
    while (messages < 1000) {
        tick(SENSOR_WHEEL_LEFT, 1);
        tick(SENSOR_WHEEL_RIGHT, -1);
    }
    EXPECT_NEAR(sent_rotation + carried_rotation(), exact_rotation(), kOne256);
    EXPECT_GT(sent_rotation, 0);
    EXPECT_NEAR(sent_distance + carried_distance(), 0.0, kOne256);
}

// N whole turns on the spot must read N * 360 degrees in the messages, not
// N * 360 * 140 / 140.43 (what a per-tick step cut to whole 1/256 degree
// would give: 0.3 % short, 46 degrees after 32 turns).
TEST_F(OdometryTest, WholeRotationsInPlaceSumToWholeTurnsOverManyMessages)
{
    const int turns = 32;
    // Per turn each wheel rolls the circle of the track: pi * track / (pi * D / 150) ticks.
    const long ticks_per_wheel = static_cast<long>(turns) * ODOMETRY_TICKS_PER_REVOLUTION *
                                 ODOMETRY_WHEEL_TRACK_MM / ODOMETRY_WHEEL_DIAMETER_MM;
    ASSERT_EQ(ticks_per_wheel * ODOMETRY_WHEEL_DIAMETER_MM,
              static_cast<long>(turns) * ODOMETRY_TICKS_PER_REVOLUTION * ODOMETRY_WHEEL_TRACK_MM)
        << "choose a number of turns that is a whole number of ticks";
    for (long i = 0; i < ticks_per_wheel; i++) {
        tick(SENSOR_WHEEL_LEFT, 1);   // turning right (clockwise)
        tick(SENSOR_WHEEL_RIGHT, -1);
    }
    // The ticks since the last message go out in one more.
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    sent_rotation += rotation;
    sent_distance += distance;
    EXPECT_GT(messages, 1000);
    EXPECT_NEAR(static_cast<double>(sent_rotation), turns * 360.0, 1.0);
    EXPECT_NEAR(static_cast<double>(sent_distance), 0.0, 1.0);

    // And back the other way: the sum returns to zero.
    for (long i = 0; i < ticks_per_wheel; i++) {
        tick(SENSOR_WHEEL_RIGHT, 1);
        tick(SENSOR_WHEEL_LEFT, -1);
    }
    odometry_take(&odo, &distance, &rotation);
    EXPECT_NEAR(static_cast<double>(sent_rotation + rotation), 0.0, 1.0);
}

TEST_F(OdometryTest, BackwardAndMixedMotionSumExactly)
{
    // An uneven pattern: backward runs, turns, single-wheel moves.
    unsigned seed = 12345;
    for (int i = 0; i < 20000; i++) {
        seed = seed * 1103515245u + 12345u;
        sensor_wheel wheel = (seed >> 16) & 1 ? SENSOR_WHEEL_LEFT : SENSOR_WHEEL_RIGHT;
        int8_t direction = ((seed >> 17) % 4 == 0) ? 1 : -1; // mostly backward
        tick(wheel, direction);
    }
    EXPECT_LT(exact_distance(), -1000.0);
    EXPECT_NEAR(sent_distance + carried_distance(), exact_distance(), kOne256);
    EXPECT_NEAR(sent_rotation + carried_rotation(), exact_rotation(), kOne256);
    // Floor division: the carried remainder is always 0 <= r < 1 unit.
    EXPECT_GE(carried_distance(), 0.0);
    EXPECT_LT(carried_distance(), 1.0);
}

TEST_F(OdometryTest, LargeAmountsSaturateAndTheRestIsCarried)
{
    for (int i = 0; i < 600; i++) { // 600 ticks each: 402 mm, never taken
        odometry_tick(&odo, SENSOR_WHEEL_LEFT, 1);
        odometry_tick(&odo, SENSOR_WHEEL_RIGHT, 1);
    }
    left_ticks = right_ticks = 600;
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_EQ(distance, 127);
    long total = distance;
    for (int i = 0; i < 5; i++) {
        odometry_take(&odo, &distance, &rotation);
        total += distance;
    }
    EXPECT_EQ(total, static_cast<long>(std::floor(exact_distance())));
}

TEST_F(OdometryTest, GiveBackRestoresWhatWasTaken)
{
    for (int i = 0; i < 30; i++) {
        odometry_tick(&odo, SENSOR_WHEEL_LEFT, 1);
    }
    int32_t before = odometry_pending_distance_256(&odo);
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_GT(distance, 0);
    EXPECT_GT(rotation, 0);
    odometry_give_back(&odo, distance, rotation);
    EXPECT_EQ(odometry_pending_distance_256(&odo), before);
}

TEST_F(OdometryTest, ZeroDirectionIsIgnored)
{
    EXPECT_FALSE(odometry_tick(&odo, SENSOR_WHEEL_LEFT, 0));
    EXPECT_EQ(odometry_pending_distance_256(&odo), 0);
}

} // namespace
