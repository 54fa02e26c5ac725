// A flood on the link while the GUI thread is busy: what waits for the GUI
// thread stays bounded (the rest is dropped and counted), the chunks that
// arrived meanwhile come as a few merged batches of bounded size, and every
// received byte still reaches the link thread's observers (the recorder).
#include <QThread>
#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <thread>

#include "link/pending_events.hpp"
#include "link/serial_link.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"

using namespace ronny::link;
using namespace ronny::test;

namespace {

std::vector<ronny::recording::TimedEvent> events(std::size_t count)
{
    std::vector<ronny::recording::TimedEvent> made(count);
    for (std::size_t i = 0; i < count; ++i)
        made[i].timeUs = i;
    return made;
}

} // namespace

TEST(PendingEvents, WakesOnceKeepsAtMostTheLimitAndCountsTheRest)
{
    PendingEvents pending;
    auto first = events(PendingEvents::kMaxWaiting - 10);
    EXPECT_TRUE(pending.add(first, 100));
    auto second = events(30);
    EXPECT_FALSE(pending.add(second, 7)); // already woken: no second wake-up
    bool more = false;
    DecodedBatch batch = pending.take(more);
    EXPECT_TRUE(more);
    EXPECT_EQ(batch.events.size(), PendingEvents::kMaxTaken);
    EXPECT_EQ(batch.receivedBytes, 107);
    EXPECT_EQ(batch.droppedEvents, 20);
    EXPECT_EQ(batch.events.front().timeUs, 0u);
    std::size_t taken = batch.events.size();
    while (more)
        taken += pending.take(more).events.size();
    EXPECT_EQ(taken, PendingEvents::kMaxWaiting);
    auto third = events(1);
    EXPECT_TRUE(pending.add(third, 3)); // all taken: the next add wakes again
}

TEST(SerialLinkFlood, WhileTheGuiThreadIsBusyWhatWaitsIsBoundedAndEveryByteIsSeen)
{
    PtyPair robot;
    SerialLink link(robot.slavePath());
    std::atomic<qint64> rawBytes{0};
    QObject::connect(link.worker(), &LinkWorker::rawReceived, link.worker(),
                     [&](const QByteArray &bytes, qint64) { rawBytes += bytes.size(); }, Qt::DirectConnection);
    std::size_t batches = 0;
    std::size_t largestBatch = 0;
    qint64 delivered = 0;
    qint64 dropped = 0;
    qint64 receivedBytes = 0;
    QObject::connect(&link, &Link::batchDecoded, [&](const DecodedBatch &batch) {
        ++batches;
        largestBatch = std::max(largestBatch, batch.events.size());
        delivered += static_cast<qint64>(batch.events.size());
        dropped += batch.droppedEvents;
        receivedBytes += batch.receivedBytes;
    });
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Open; }));

    // The GUI thread writes the flood and processes no events meanwhile.
    const int frames = 200000;
    QByteArray flood;
    for (int i = 0; i < frames; ++i)
        flood += positionFrame(i % 30, (i / 30) % 30);
    robot.write(flood);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (rawBytes < flood.size() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(rawBytes.load(), flood.size());
    // The worker decodes a chunk right after reporting its bytes: a call
    // queued to its thread now runs when the last chunk's events wait, so
    // the GUI thread starts taking only then (on a loaded machine it would
    // otherwise take while the worker still adds, and more get through).
    std::atomic<bool> workerDone{false};
    QMetaObject::invokeMethod(link.worker(), [&] { workerDone = true; }, Qt::QueuedConnection);
    while (!workerDone && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(workerDone.load());

    ASSERT_TRUE(waitUntil([&] { return delivered + dropped == frames; }, 10000))
        << delivered << " delivered, " << dropped << " dropped";
    EXPECT_LE(delivered, static_cast<qint64>(PendingEvents::kMaxWaiting) + 2 * static_cast<qint64>(PendingEvents::kMaxTaken));
    EXPECT_GE(dropped, frames - static_cast<qint64>(PendingEvents::kMaxWaiting) - 2 * static_cast<qint64>(PendingEvents::kMaxTaken));
    EXPECT_LE(largestBatch, PendingEvents::kMaxTaken);
    // Merged: a few dozen batches, not one per chunk read from the port.
    EXPECT_LE(batches, 4 * PendingEvents::kMaxWaiting / PendingEvents::kMaxTaken);
    EXPECT_EQ(receivedBytes, flood.size());
    std::printf("[ measure  ] %d frames: %lld delivered in %zu batches, %lld dropped\n", frames,
                static_cast<long long>(delivered), batches, static_cast<long long>(dropped));
}
