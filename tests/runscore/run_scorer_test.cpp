// A scored run from scripted events: the errors of the readings within each
// straight (not those of turns, reversing, manual driving or no usable
// side) give the straight's RMS, peak and zero crossings per metre; the run
// and each regulator setting total them.
#include <gtest/gtest.h>

#include <cmath>

#include "runscore/run_scorer.hpp"
#include "tests/runscore/relay_period.hpp"

using namespace ronny;
using namespace ronny::runscore;
using namespace ronny::test;

namespace {

recording::TimedEvent received(uint64_t timeUs, Message message)
{
    recording::TimedEvent timed;
    timed.timeUs = timeUs;
    timed.event.message = std::move(message);
    return timed;
}

// Both walls usable, e = (left - right): the left sensors read 140 + e/2,
// the right ones 140 - e/2 (e even).
recording::TimedEvent readingWithError(uint64_t timeUs, int errorMm)
{
    Msg<RONNY_MSG_SENSOR_RELAY> relay;
    const auto left = static_cast<uint16_t>(140 + errorMm / 2);
    const auto right = static_cast<uint16_t>(140 - errorMm / 2);
    relay.mm = {left, left, right, right, 500};
    return received(timeUs, relay);
}

recording::TimedEvent odometryEvent(uint64_t timeUs, int distanceMm, int rotationDeg)
{
    Msg<RONNY_MSG_ODOMETRY> message;
    message.distance_mm = distanceMm;
    message.rotation_deg = rotationDeg;
    return received(timeUs, message);
}

recording::TimedEvent gains(uint64_t timeUs, int kpByte, int kdByte, int trim)
{
    Msg<RONNY_MSG_REGULATOR_SETTINGS> report;
    report.kp = kpByte;
    report.kd = kdByte;
    report.trim = trim;
    return received(timeUs, report);
}

// A straight of `errors.size()` relay periods at 100 mm each, a reading
// between two odometry messages, from `t`; ends with a turn in place.
void driveStraight(RunScorer &scorer, uint64_t &t, const std::vector<int> &errors)
{
    for (const int error : errors) {
        scorer.apply(odometryEvent(t += kRelayUs / 2, 100, 0));
        scorer.apply(readingWithError(t += kRelayUs / 2, error));
    }
    scorer.apply(odometryEvent(t += kRelayUs / 2, 100, 0));
    scorer.apply(readingWithError(t += kRelayUs / 2, 60)); // turning: not counted
    scorer.apply(odometryEvent(t += kRelayUs / 2, 0, 90));
}
} // namespace

TEST(RunScorer, EachStraightGetsTheRmsPeakAndCrossingsPerMetreOfItsErrors)
{
    RunScorer scorer;
    uint64_t t = 0;
    scorer.apply(gains(t, 100, 145, 4));
    driveStraight(scorer, t, {10, -10, 20, -20, 0, 20});
    ASSERT_EQ(scorer.straights().size(), 1u);
    const StraightScore &first = scorer.straights().front();
    EXPECT_EQ(first.number, 1);
    EXPECT_DOUBLE_EQ(first.stretch.lengthMm, 700.0);
    EXPECT_EQ(first.error.samples(), 6);
    EXPECT_NEAR(first.error.rmsMm(), std::sqrt((100.0 + 100 + 400 + 400 + 0 + 400) / 6), 1e-9);
    EXPECT_EQ(first.error.peakMm(), 20);
    // +10 -10 +20 -20 (0) +20: four changes of sign.
    EXPECT_EQ(first.error.zeroCrossings(), 4);
    EXPECT_NEAR(first.error.crossingsPerMetre(), 4 / 0.7, 1e-9);
    ASSERT_TRUE(first.gains);
    EXPECT_EQ(*first.gains, (RegulatorGains{3200, 4640, 4}));
}

TEST(RunScorer, TheRunAndEachSettingTotalTheirStraights)
{
    RunScorer scorer;
    uint64_t t = 0;
    scorer.apply(gains(t, 100, 145, 0));
    driveStraight(scorer, t, {4, 4, 4, 4});
    scorer.apply(gains(t, 200, 145, 0));
    driveStraight(scorer, t, {-8, 8, -8, 8});
    driveStraight(scorer, t, {8, -8, 8, -8});
    scorer.finish();
    ASSERT_EQ(scorer.straightCount(), 3);
    EXPECT_EQ(scorer.total().stretches(), 3);
    EXPECT_EQ(scorer.total().samples(), 12);
    EXPECT_EQ(scorer.total().peakMm(), 8);
    EXPECT_EQ(scorer.total().zeroCrossings(), 6); // none across two straights
    EXPECT_DOUBLE_EQ(scorer.total().lengthMm(), 1500.0);
    ASSERT_EQ(scorer.byGains().size(), 2u);
    EXPECT_EQ(scorer.byGains()[0].first.kp, 3200);
    EXPECT_EQ(scorer.byGains()[0].second.rmsMm(), 4.0);
    EXPECT_EQ(scorer.byGains()[0].second.zeroCrossings(), 0);
    EXPECT_EQ(scorer.byGains()[1].first.kp, 6400);
    EXPECT_EQ(scorer.byGains()[1].second.stretches(), 2);
    EXPECT_EQ(scorer.byGains()[1].second.rmsMm(), 8.0);
    EXPECT_NEAR(scorer.byGains()[1].second.crossingsPerMetre(), 6 / 1.0, 1e-9);
}

TEST(RunScorer, ManualDrivingAndReadingsWithoutAUsableSideAreNotScored)
{
    RunScorer scorer;
    uint64_t t = 0;
    scorer.apply(received(t, Msg<RONNY_MSG_MANUAL_MODE>{}));
    driveStraight(scorer, t, {30, 30, 30, 30, 30});
    EXPECT_EQ(scorer.straightCount(), 0);

    scorer.apply(received(t, Msg<RONNY_MSG_AUTONOMOUS_MODE>{}));
    for (int i = 0; i < 5; ++i) {
        scorer.apply(odometryEvent(t += kRelayUs / 2, 100, 0));
        Msg<RONNY_MSG_SENSOR_RELAY> open;
        open.mm = {400, 400, 400, 400, 500}; // no wall either side
        scorer.apply(received(t += kRelayUs / 2, open));
    }
    scorer.apply(readingWithError(t += kRelayUs, 50)); // 0.6 s without odometry: it stood
    scorer.apply(readingWithError(t += kRelayUs * 3, 50));
    ASSERT_EQ(scorer.straightCount(), 1);
    EXPECT_EQ(scorer.straights().back().error.samples(), 0);
    EXPECT_EQ(scorer.straights().back().error.rmsMm(), 0.0);
    EXPECT_EQ(scorer.total().samples(), 0);
}
