// Traffic counters and their per-second rates.
#include <QSignalSpy>
#include <gtest/gtest.h>

#include "model/link_stats.hpp"

using namespace ronny::model;

TEST(LinkStats, RatesOverTheSampleInterval)
{
    LinkStats stats;
    stats.sample(1000);
    stats.addBytesIn(2300);
    stats.addBytesOut(42);
    stats.addMessages(150);
    stats.addError(RONNY_ERROR_TRUNCATED);
    stats.sample(3000); // two seconds later
    EXPECT_DOUBLE_EQ(stats.bytesInPerSecond(), 1150);
    EXPECT_DOUBLE_EQ(stats.bytesOutPerSecond(), 21);
    EXPECT_DOUBLE_EQ(stats.messagesPerSecond(), 75);
    EXPECT_EQ(stats.totals().errors[RONNY_ERROR_TRUNCATED], 1);
    stats.sample(4000); // a quiet second
    EXPECT_DOUBLE_EQ(stats.bytesInPerSecond(), 0);
    EXPECT_EQ(stats.totals().bytesIn, 2300);
}

TEST(LinkStats, ResetZeroesEverything)
{
    LinkStats stats;
    stats.addBytesIn(5);
    stats.addError(RONNY_ERROR_UNKNOWN_HEADER);
    stats.reset();
    EXPECT_EQ(stats.totals().bytesIn, 0);
    EXPECT_EQ(stats.totals().errors[RONNY_ERROR_UNKNOWN_HEADER], 0);
}
