#include <gtest/gtest.h>

#include "core/sensor/reflectance.h"

namespace {

// The 8-bit reading is the top 8 bits of the 10-bit value (ADCH of a
// left-adjusted conversion, as 2015 read it).
TEST(Reflectance, ReadingIsTheTopEightBits)
{
    EXPECT_EQ(reflectance_reading(0), 0);
    EXPECT_EQ(reflectance_reading(3), 0);
    EXPECT_EQ(reflectance_reading(4), 1);
    EXPECT_EQ(reflectance_reading(102), 25);
    EXPECT_EQ(reflectance_reading(1023), 255);
    EXPECT_EQ(reflectance_reading(5000), 255); // beyond 10 bits: full scale
}

// v + floor((255 - v) / 2): halfway between the floor and 5 V.
TEST(Reflectance, ReferenceIsHalfwayToFullScale)
{
    EXPECT_EQ(reflectance_reference_for(0, REFLECTANCE_THRESHOLD_256), 127);
    EXPECT_EQ(reflectance_reference_for(25, REFLECTANCE_THRESHOLD_256), 140);
    EXPECT_EQ(reflectance_reference_for(100, REFLECTANCE_THRESHOLD_256), 177);
    EXPECT_EQ(reflectance_reference_for(254, REFLECTANCE_THRESHOLD_256), 254);
    EXPECT_EQ(reflectance_reference_for(255, REFLECTANCE_THRESHOLD_256), 255);
}

TEST(Reflectance, CalibrationUsesTheLatestReadingAndReturnsIt)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_EQ(refl.reference_duty, REFLECTANCE_DEFAULT_DUTY);
    EXPECT_FALSE(refl.calibrated);
    reflectance_sample(&refl, 900);
    reflectance_sample(&refl, 400); // reading 100
    EXPECT_EQ(reflectance_calibrate(&refl), 100);
    EXPECT_EQ(refl.reference_duty, 177);
    EXPECT_TRUE(refl.calibrated);
}

TEST(Reflectance, RisingEdgeIsATapeEdge)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 1000));
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 1010));
    EXPECT_FALSE(reflectance_comparator(&refl, 1, 1020)); // still on tape
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 1500)); // leaving tape
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 2000));  // the next strip
}

TEST(Reflectance, ChatterWithinTheHoldoffIsNotReported)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 5000));
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 5002));
    EXPECT_FALSE(reflectance_comparator(&refl, 1, 5004));
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 5050));
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 5000 + REFLECTANCE_HOLDOFF_MS));
}

TEST(Reflectance, HoldoffWorksAcrossClockWrap)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 0xFFFFFFF0u));
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 0xFFFFFFF8u));
    EXPECT_FALSE(reflectance_comparator(&refl, 1, 10)); // 26 ms later
    EXPECT_FALSE(reflectance_comparator(&refl, 0, 200));
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 300));
}

TEST(Reflectance, StartingOnTapeIsAnEdge)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_TRUE(reflectance_comparator(&refl, 1, 0));
}

} // namespace
