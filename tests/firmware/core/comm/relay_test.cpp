#include <gtest/gtest.h>

#include "core/comm/relay.h"

namespace {

TEST(SensorDecimator, FirstAndThenEveryFifth)
{
    sensor_decimator decimator;
    sensor_decimator_init(&decimator);
    int relayed = 0;
    for (int i = 0; i < 25; i++) {
        bool relay = sensor_decimator_take(&decimator);
        EXPECT_EQ(relay, i % 5 == 0) << i;
        relayed += relay;
    }
    EXPECT_EQ(relayed, 5); // 25 Hz in, 5 Hz out
}

TEST(OdometrySummer, NothingSummedIsNeverDue)
{
    odometry_summer summer;
    odometry_summer_init(&summer);
    EXPECT_FALSE(odometry_summer_due(&summer, 0));
    odometry_summer_add(&summer, 3, -3);
    odometry_summer_add(&summer, -3, 3);
    EXPECT_FALSE(odometry_summer_due(&summer, 1000));
}

TEST(OdometrySummer, SumsUntilThePeriodHasPassed)
{
    odometry_summer summer;
    odometry_summer_init(&summer);
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_summer_add(&summer, 3, 1);
    ASSERT_TRUE(odometry_summer_due(&summer, 0)); // the first goes at once
    odometry_summer_take(&summer, 0, &distance, &rotation);
    EXPECT_EQ(distance, 3);
    EXPECT_EQ(rotation, 1);
    odometry_summer_add(&summer, 3, 2);
    odometry_summer_add(&summer, 4, -5);
    EXPECT_FALSE(odometry_summer_due(&summer, RELAY_ODOMETRY_PERIOD_MS - 1));
    ASSERT_TRUE(odometry_summer_due(&summer, RELAY_ODOMETRY_PERIOD_MS));
    odometry_summer_take(&summer, RELAY_ODOMETRY_PERIOD_MS, &distance, &rotation);
    EXPECT_EQ(distance, 7);
    EXPECT_EQ(rotation, -3);
}

TEST(OdometrySummer, SaturatesAndCarriesTheRest)
{
    odometry_summer summer;
    odometry_summer_init(&summer);
    for (int i = 0; i < 50; i++) {
        odometry_summer_add(&summer, 4, -3); // 200 mm, -150 degrees
    }
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_summer_take(&summer, 0, &distance, &rotation);
    EXPECT_EQ(distance, 127);
    EXPECT_EQ(rotation, -128);
    EXPECT_FALSE(odometry_summer_due(&summer, RELAY_ODOMETRY_PERIOD_MS - 1));
    ASSERT_TRUE(odometry_summer_due(&summer, RELAY_ODOMETRY_PERIOD_MS));
    odometry_summer_take(&summer, RELAY_ODOMETRY_PERIOD_MS, &distance, &rotation);
    EXPECT_EQ(distance, 73);
    EXPECT_EQ(rotation, -22);
    EXPECT_FALSE(odometry_summer_due(&summer, 10000));
}

TEST(OdometrySummer, GiveBackKeepsTheValues)
{
    odometry_summer summer;
    odometry_summer_init(&summer);
    odometry_summer_add(&summer, 10, 5);
    int8_t distance = 0;
    int8_t rotation = 0;
    odometry_summer_take(&summer, 0, &distance, &rotation);
    odometry_summer_give_back(&summer, distance, rotation);
    EXPECT_FALSE(odometry_summer_due(&summer, RELAY_ODOMETRY_PERIOD_MS - 1)); // waits a period
    odometry_summer_take(&summer, RELAY_ODOMETRY_PERIOD_MS, &distance, &rotation);
    EXPECT_EQ(distance, 10);
    EXPECT_EQ(rotation, 5);
}

} // namespace
