// The regulator's error by the 2015 rules (system section 3): e = xv - xh
// with both sides usable, xv - 140 with the left alone, 140 - xh with the
// right alone, 0 with neither; a side is unusable when a sensor reads more
// than 300 mm or changes faster than 350 mm/s, here over the 200 ms between
// the readings the station receives.
#include <gtest/gtest.h>

#include "runscore/wall_error.hpp"
#include "tests/runscore/relay_period.hpp"

using namespace ronny::runscore;
using namespace ronny::test;

namespace {
// Sensor order of 0x40: left rear, left front, right front, right rear, front.
std::array<uint16_t, 5> reading(uint16_t leftRear, uint16_t leftFront, uint16_t rightFront, uint16_t rightRear)
{
    return {leftRear, leftFront, rightFront, rightRear, 400};
}
} // namespace

TEST(WallError, BothSidesGiveTheLeftMeanMinusTheRightMean)
{
    WallError error;
    const WallErrorSample sample = error.sample(0, reading(150, 160, 120, 130));
    EXPECT_EQ(sample.errorMm, 155 - 125);
    EXPECT_TRUE(sample.leftUsable);
    EXPECT_TRUE(sample.rightUsable);
}

TEST(WallError, OneSideAloneIsMeasuredFromTheCentreLine)
{
    WallError left;
    const WallErrorSample leftOnly = left.sample(0, reading(100, 110, 301, 200));
    EXPECT_EQ(leftOnly.errorMm, 105 - 140);
    EXPECT_FALSE(leftOnly.rightUsable);
    WallError right;
    const WallErrorSample rightOnly = right.sample(0, reading(400, 120, 170, 150));
    EXPECT_EQ(rightOnly.errorMm, 140 - 160);
    EXPECT_FALSE(rightOnly.leftUsable);
    WallError none;
    const WallErrorSample neither = none.sample(0, reading(65535, 65535, 310, 320));
    EXPECT_EQ(neither.errorMm, 0);
    EXPECT_FALSE(neither.regulated());
}

TEST(WallError, ASideThatChangesFasterThan350MmPerSecondIsNotUsed)
{
    WallError error;
    error.sample(0, reading(140, 140, 140, 140));
    // 70 mm in 200 ms is 350 mm/s: still usable.
    const WallErrorSample atTheLimit = error.sample(kRelayUs, reading(210, 140, 140, 140));
    EXPECT_TRUE(atTheLimit.leftUsable);
    EXPECT_EQ(atTheLimit.errorMm, 175 - 140);
    // 72 mm in 200 ms is 360 mm/s: the left side opens (a corner ahead).
    const WallErrorSample tooFast = error.sample(2 * kRelayUs, reading(282, 140, 140, 140));
    EXPECT_FALSE(tooFast.leftUsable);
    EXPECT_TRUE(tooFast.rightUsable);
    EXPECT_EQ(tooFast.errorMm, 140 - 140);
}

TEST(WallError, ReadingsThatArriveBunchedAreTakenAsTheRelaysPeriodApart)
{
    WallError error;
    error.sample(0, reading(140, 140, 140, 140));
    // 70 mm, but arriving 5 ms after the previous reading (held back on the
    // way): the robot measured them 200 ms apart, so 350 mm/s, usable.
    const WallErrorSample bunched = error.sample(5'000, reading(210, 140, 140, 140));
    EXPECT_TRUE(bunched.leftUsable);
    EXPECT_EQ(bunched.errorMm, 175 - 140);
    // 72 mm is too fast whenever it arrives.
    const WallErrorSample tooFast = error.sample(10'000, reading(282, 140, 140, 140));
    EXPECT_FALSE(tooFast.leftUsable);
}

TEST(WallError, NoRateIsTakenAcrossAGapOrRestart)
{
    WallError error;
    error.sample(0, reading(140, 140, 140, 140));
    // 150 mm more, but 1.2 s later (the link was silent): no rate, usable.
    const WallErrorSample afterGap = error.sample(1'200'000, reading(290, 290, 140, 140));
    EXPECT_TRUE(afterGap.leftUsable);
    EXPECT_EQ(afterGap.errorMm, 290 - 140);
    error.restart();
    const WallErrorSample afterRestart = error.sample(1'400'000, reading(140, 140, 140, 140));
    EXPECT_TRUE(afterRestart.leftUsable);
}
