#include <gtest/gtest.h>

#include "reflectance.h"

namespace {

TEST(Reflectance, ReferenceIsHalfwayToFullScale)
{
    EXPECT_EQ(reflectance_reference_for(0), 128);    // (0 + 255) / 2 = 127.5
    EXPECT_EQ(reflectance_reference_for(1023), 255); // already at full scale
    EXPECT_EQ(reflectance_reference_for(512), 191);  // (127.6 + 255) / 2 = 191.3
    EXPECT_EQ(reflectance_reference_for(200), 152);  // (49.9 + 255) / 2 = 152.4
    EXPECT_EQ(reflectance_reference_for(5000), 255); // beyond 10 bits: full scale
}

TEST(Reflectance, CalibrationUsesTheLatestReading)
{
    reflectance refl;
    reflectance_init(&refl);
    EXPECT_EQ(refl.reference_duty, REFLECTANCE_DEFAULT_DUTY);
    reflectance_sample(&refl, 900);
    reflectance_sample(&refl, 200);
    EXPECT_EQ(reflectance_calibrate(&refl), 152);
    EXPECT_EQ(refl.reference_duty, 152);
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
