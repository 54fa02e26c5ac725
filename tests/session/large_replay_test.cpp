// A long recording replays record by record: the replay never holds more
// than a bounded number of decoded events or hands over a bigger batch than
// ReplayLink::kMaxBatchEvents, whatever the file's size, and seeking forwards
// and backwards over the whole file replays exactly the messages up to the
// new position (counted by decoding the whole file apart).
#include <QTemporaryDir>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "recording/reader.hpp"
#include "recording/timed_decoder.hpp"
#include "session/session.hpp"
#include "tests/support/long_session.hpp"
#include "tests/support/scanned_replay.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::test;

namespace {

constexpr int kMinutes = 4;

// Resident memory of this process in MB, for the printed figure.
double residentMb()
{
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    long resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / 1e6;
}

// Session times of every event, decoded from the whole file at once.
std::vector<uint64_t> eventTimes(const QString &path)
{
    const ronny::recording::Recording recording = ronny::recording::readRecordingFile(path.toStdString());
    ronny::recording::TimedDecoder decoder;
    std::vector<ronny::recording::TimedEvent> events;
    for (const ronny::recording::Record &record : recording.records) {
        decoder.feed(record, events);
    }
    decoder.finish(events);
    std::vector<uint64_t> times;
    for (const auto &event : events) {
        times.push_back(event.timeUs);
    }
    return times;
}

std::size_t countUpTo(const std::vector<uint64_t> &times, uint64_t timeUs)
{
    return static_cast<std::size_t>(std::count_if(times.begin(), times.end(), [timeUs](uint64_t t) { return t <= timeUs; }));
}

} // namespace

TEST(LargeReplay, HoldsABoundedNumberOfEventsAndSeeksOverTheWholeFile)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("long.ronnyrec"));
    writeLongSession(path, kMinutes);
    const std::vector<uint64_t> times = eventTimes(path);
    const double before = residentMb();

    Session session;
    ASSERT_TRUE(openScannedReplay(session, path));
    ReplayLink *replay = session.replay();
    EXPECT_EQ(replay->timeline().eventCount(), times.size());
    EXPECT_EQ(replay->durationUs(), static_cast<uint64_t>(kMinutes) * 60 * 1000000 - 100000);
    std::size_t largestBatch = 0;
    std::size_t mostHeld = 0;
    QObject::connect(replay, &Link::batchDecoded, [&](const DecodedBatch &batch) {
        largestBatch = std::max(largestBatch, batch.events.size());
        mostHeld = std::max(mostHeld, replay->eventsHeld());
    });

    const uint64_t targets[] = {replay->durationUs(), replay->durationUs() / 3, replay->durationUs() * 3 / 4, 0};
    for (uint64_t target : targets) {
        replay->seek(target);
        replay->finishSeek();
        EXPECT_EQ(replay->positionUs(), target);
        EXPECT_EQ(replay->eventsReplayed(), countUpTo(times, target)) << "at " << target << " us";
    }
    EXPECT_EQ(largestBatch, ReplayLink::kMaxBatchEvents);
    // The events of one record at most: a few messages here.
    EXPECT_LE(mostHeld, 8u);
    std::printf("replay of %lld bytes, %zu events: resident %.1f MB before opening, %.1f MB after seeking over it\n",
                static_cast<long long>(QFileInfo(path).size()), times.size(), before, residentMb());
}
