// Delays between reconnection attempts.
#include <gtest/gtest.h>

#include "link/reconnect_backoff.hpp"

using namespace ronny::link;

TEST(ReconnectBackoff, DoublesUpToTheLongestDelay)
{
    ReconnectBackoff backoff;
    EXPECT_EQ(backoff.nextDelayMs(), 250);
    EXPECT_EQ(backoff.nextDelayMs(), 500);
    EXPECT_EQ(backoff.nextDelayMs(), 1000);
    EXPECT_EQ(backoff.nextDelayMs(), 2000);
    EXPECT_EQ(backoff.nextDelayMs(), 4000);
    EXPECT_EQ(backoff.nextDelayMs(), 4000);
    EXPECT_EQ(backoff.attempts(), 6);
    backoff.reset();
    EXPECT_EQ(backoff.nextDelayMs(), 250);
}
