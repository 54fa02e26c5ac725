// Odometry with the 2015 scales: 90/256 mm and 165/256 degree per tick of
// one wheel, counter-clockwise positive, remainders carried.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/sensor/odometry.h"

namespace {

const double kOne256 = 1.0 / 256.0;

class OdometryTest : public ::testing::Test {
protected:
    void SetUp() override { odometry_init(&odo); }

    // One tick; if a message is due, takes it and adds it to the sums.
    void tick(sensor_wheel wheel, int8_t direction)
    {
        (wheel == SENSOR_WHEEL_LEFT ? left_ticks : right_ticks) += direction;
        if (odometry_tick(&odo, wheel, direction)) {
            int8_t distance = 0;
            int8_t rotation = 0;
            odometry_take(&odo, &distance, &rotation);
            sent_distance += distance;
            sent_rotation += rotation;
            messages++;
        }
    }

    // (L + R) * 90 / 256 and (R - L) * 165 / 256, exactly.
    double exact_distance() const { return (left_ticks + right_ticks) * 90.0 / 256.0; }
    double exact_rotation() const { return (right_ticks - left_ticks) * 165.0 / 256.0; }
    double carried_distance() const { return odometry_pending_distance_256(&odo) * kOne256; }
    double carried_rotation() const { return odometry_pending_rotation_256(&odo) * kOne256; }

    odometry odo{};
    long left_ticks = 0;
    long right_ticks = 0;
    long sent_distance = 0;
    long sent_rotation = 0;
    long messages = 0;
};

TEST_F(OdometryTest, ScalesAreThoseOf2015)
{
    EXPECT_EQ(ODOMETRY_DISTANCE_PER_TICK_256, 90);
    EXPECT_EQ(ODOMETRY_ROTATION_PER_TICK_256, 165);
    odometry_tick(&odo, SENSOR_WHEEL_LEFT, 1);
    EXPECT_EQ(odometry_pending_distance_256(&odo), 90);
    EXPECT_EQ(odometry_pending_rotation_256(&odo), -165);
    odometry_tick(&odo, SENSOR_WHEEL_RIGHT, 1);
    EXPECT_EQ(odometry_pending_distance_256(&odo), 180);
    EXPECT_EQ(odometry_pending_rotation_256(&odo), 0);
}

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
    EXPECT_EQ(sent_distance, 3);  // 9 * 90 / 256 = 3.16 mm
    EXPECT_EQ(sent_rotation, -1); // one left tick more: -0.64 degree, rounded down
    EXPECT_DOUBLE_EQ(carried_distance(), exact_distance() - 3);
    EXPECT_DOUBLE_EQ(carried_rotation(), exact_rotation() + 1);
}

// Right wheel forward, left wheel backward: the 2015 left turn, positive.
TEST_F(OdometryTest, TheLeftTurnIsPositive)
{
    while (messages < 10) {
        tick(SENSOR_WHEEL_RIGHT, 1);
        tick(SENSOR_WHEEL_LEFT, -1);
    }
    EXPECT_GT(sent_rotation, 0);
    EXPECT_DOUBLE_EQ(sent_rotation + carried_rotation(), exact_rotation());
    EXPECT_DOUBLE_EQ(sent_distance + carried_distance(), 0.0);
}

// The remainder carry keeps any number of messages exactly on the truth.
TEST_F(OdometryTest, ThousandMessagesSumToTheExactDistance)
{
    while (messages < 1000) {
        tick(SENSOR_WHEEL_LEFT, 1);
        tick(SENSOR_WHEEL_RIGHT, 1);
    }
    EXPECT_DOUBLE_EQ(sent_distance + carried_distance(), exact_distance());
    EXPECT_GE(exact_distance() - sent_distance, 0.0);
    EXPECT_LT(exact_distance() - sent_distance, 1.0);
    // Each message covers 9 or 10 ticks = 3.2-3.5 mm: dropping the remainder
    // would send 3 mm each and end up far short.
    EXPECT_GT(exact_distance() - 1000 * 3, 100.0);
}

// A quarter turn in place: 70 ticks of each wheel, 140 in all, turn the
// robot 140 * 165 / 256 = 90.2 degrees; the messages add up to that.
TEST_F(OdometryTest, RotationInPlaceSumsExactly)
{
    for (int i = 0; i < 70; i++) {
        tick(SENSOR_WHEEL_RIGHT, 1);
        tick(SENSOR_WHEEL_LEFT, -1);
    }
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_EQ(sent_rotation + rotation, 90); // 140 * 165 / 256 = 90.2
    EXPECT_EQ(sent_distance + distance, 0);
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
    EXPECT_DOUBLE_EQ(sent_distance + carried_distance(), exact_distance());
    EXPECT_DOUBLE_EQ(sent_rotation + carried_rotation(), exact_rotation());
    // Floor division: right after a message the carried remainder is
    // 0 <= r < 1 unit, backward too.
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_GE(carried_distance(), 0.0);
    EXPECT_LT(carried_distance(), 1.0);
    EXPECT_GE(carried_rotation(), 0.0);
    EXPECT_LT(carried_rotation(), 1.0);
}

TEST_F(OdometryTest, LargeAmountsSaturateAndTheRestIsCarried)
{
    for (int i = 0; i < 600; i++) { // 600 ticks each: 421.9 mm, never taken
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
        odometry_tick(&odo, SENSOR_WHEEL_RIGHT, 1);
    }
    const int32_t distance_before = odometry_pending_distance_256(&odo);
    const int32_t rotation_before = odometry_pending_rotation_256(&odo);
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_take(&odo, &distance, &rotation);
    EXPECT_EQ(distance, 10); // 30 * 90 / 256 = 10.5
    EXPECT_EQ(rotation, 19); // 30 * 165 / 256 = 19.3
    odometry_give_back(&odo, distance, rotation);
    EXPECT_EQ(odometry_pending_distance_256(&odo), distance_before);
    EXPECT_EQ(odometry_pending_rotation_256(&odo), rotation_before);
}

TEST_F(OdometryTest, ZeroDirectionIsIgnored)
{
    EXPECT_FALSE(odometry_tick(&odo, SENSOR_WHEEL_LEFT, 0));
    EXPECT_EQ(odometry_pending_distance_256(&odo), 0);
}

} // namespace
