// The sensor history keeps what the user asks it to keep.
#include <gtest/gtest.h>

#include "model/sensor_history.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/sensor_samples.hpp"

using namespace ronny::model;
using namespace ronny::test;

TEST(SensorHistory, KeepsTheBufferLengthTheUserSets)
{
    SensorHistory history;
    history.setBufferSeconds(10);
    fillSeconds(history, 0, 100);
    // Old data goes in bulk, a tenth of the buffer at a time.
    EXPECT_GE(history.firstTime(), history.lastTime() - 10 * 1.1 - 0.2);
    history.setBufferSeconds(SensorHistory::kWholeSession);
    fillSeconds(history, 100.2, 200);
    EXPECT_LT(history.firstTime(), 100);
}

TEST(SensorHistory, AFloodWithinTheSecondsStaysWithinThePointBudget)
{
    // 100x the link rate for a minute: far more relays than the budget holds.
    SensorHistory history;
    const uint16_t mm[RONNY_IR_COUNT] = {100, 200, 300, 400, 500};
    const auto relay = decodeOne(relayFrame(mm));
    const std::size_t count = SensorHistory::kMaxPointsPerSeries + SensorHistory::kMaxPointsPerSeries / 2;
    for (std::size_t i = 0; i < count; ++i)
        history.add(60.0 * static_cast<double>(i) / static_cast<double>(count), relay);
    for (int series = 0; series < SensorHistory::kIrSeries; ++series) {
        EXPECT_LE(history.series(series).size(), SensorHistory::kMaxPointsPerSeries);
        EXPECT_GT(history.series(series).size(), SensorHistory::kMaxPointsPerSeries / 2);
    }
    EXPECT_GT(history.firstTime(), 10.0); // the oldest went first
    EXPECT_NEAR(history.lastTime(), 60.0, 0.01);
}

TEST(SensorHistory, ASilenceOfMoreThanASecondIsAnOutage)
{
    SensorHistory history;
    fillSeconds(history, 0, 2);
    EXPECT_TRUE(history.outages().empty());
    fillSeconds(history, 5, 6);
    ASSERT_EQ(history.outages().size(), 1u);
    EXPECT_NEAR(history.outages()[0].from, 2.1, 1e-9); // the last odometry before the silence
    EXPECT_NEAR(history.outages()[0].to, 5.0, 1e-9);
    EXPECT_TRUE(history.outageBetween(2.0, 5.2));
    EXPECT_FALSE(history.outageBetween(0.0, 2.0));
    EXPECT_FALSE(history.outageBetween(5.0, 6.0));
    history.clear();
    EXPECT_TRUE(history.outages().empty());
}
