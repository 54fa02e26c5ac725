// Straight stretches from odometry as the robot sends it: forward with the
// heading in a band, ended by a turn, a reversal or standing still.
#include <gtest/gtest.h>

#include "runscore/straight_finder.hpp"
#include "tests/runscore/relay_period.hpp"

using namespace ronny::runscore;
using namespace ronny::test;

TEST(StraightFinder, ACorridorDrivenWithSmallCorrectionsIsOneStretchEndedByTheTurn)
{
    StraightFinder finder;
    uint64_t t = 0;
    const int corrections[] = {0, 2, -3, 1, 3, -2, -1, 2};
    for (const int rotation : corrections) {
        t += kRelayUs;
        EXPECT_FALSE(finder.odometry(t, 100, rotation));
    }
    const uint64_t lastOnTheLine = t;
    t += kRelayUs;
    const auto stretch = finder.odometry(t, 90, -82); // an arc through the corner
    ASSERT_TRUE(stretch);
    EXPECT_EQ(stretch->beginUs, kRelayUs);
    EXPECT_EQ(stretch->endUs, lastOnTheLine);
    EXPECT_DOUBLE_EQ(stretch->lengthMm, 800.0);
    EXPECT_FALSE(finder.driving());
}

TEST(StraightFinder, StandingStillReversingAndShortDrivesEndOrMakeNoStretch)
{
    StraightFinder finder;
    for (uint64_t t = kRelayUs; t <= 5 * kRelayUs; t += kRelayUs) {
        finder.odometry(t, 100, 0);
    }
    // No odometry for 0.6 s: the robot stands.
    EXPECT_FALSE(finder.tick(5 * kRelayUs + StraightFinder::kStillUs - 1));
    const auto stood = finder.tick(5 * kRelayUs + StraightFinder::kStillUs);
    ASSERT_TRUE(stood);
    EXPECT_DOUBLE_EQ(stood->lengthMm, 500.0);

    uint64_t t = 10'000'000;
    finder.odometry(t += kRelayUs, 200, 0);
    finder.odometry(t += kRelayUs, 200, 1);
    const auto reversed = finder.odometry(t += kRelayUs, -20, 0);
    ASSERT_TRUE(reversed);
    EXPECT_DOUBLE_EQ(reversed->lengthMm, 400.0);

    finder.odometry(t += kRelayUs, 150, 0);
    EXPECT_FALSE(finder.odometry(t += kRelayUs, 100, 40)) << "250 mm is shorter than a stretch";
    finder.odometry(t += kRelayUs, 0, 90); // a turn in place
    EXPECT_FALSE(finder.driving());
}

TEST(StraightFinder, ADriftOfTheHeadingBeyondTheBandEndsTheStretchWhereItLeft)
{
    StraightFinder finder;
    uint64_t t = 0;
    for (int i = 0; i < 4; ++i) {
        finder.odometry(t += kRelayUs, 100, 2); // 2, 4, 6, 8 degrees: in the band
    }
    const auto drifted = finder.odometry(t += kRelayUs, 100, 2); // 10 degrees
    ASSERT_TRUE(drifted);
    EXPECT_EQ(drifted->endUs, 4 * kRelayUs);
    EXPECT_DOUBLE_EQ(drifted->lengthMm, 400.0);
}
