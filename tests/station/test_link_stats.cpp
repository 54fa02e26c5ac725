// Traffic counters and their per-second rates.
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/port_watcher.hpp"
#include "link/reconnect_backoff.hpp"
#include "model/link_stats.hpp"

using namespace ronny::link;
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

TEST(PortWatcher, ReadsTheSystemListOffTheGuiThread)
{
    PortWatcher watcher(QString{});
    QSignalSpy read(&watcher, &PortWatcher::portsRead);
    ASSERT_TRUE(read.wait(3000));
    EXPECT_EQ(watcher.ports(), PortWatcher::listPorts());
}

TEST(PortWatcher, ANewDeviceNodeTriggersARead)
{
    QTemporaryDir devices;
    PortWatcher watcher(devices.path());
    QSignalSpy read(&watcher, &PortWatcher::portsRead);
    ASSERT_TRUE(read.wait(3000)); // the first read at start
    read.clear();
    QFile node(devices.filePath(QStringLiteral("rfcomm0")));
    ASSERT_TRUE(node.open(QIODevice::WriteOnly));
    node.close();
    // Well before the 10 s safety poll.
    EXPECT_TRUE(read.wait(2000));
}
