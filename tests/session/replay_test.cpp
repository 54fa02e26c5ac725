// Replaying a session recording through the session: seeking shows the state
// decoding up to that point gives, stepping goes one received message at a
// time, pause stops the clock, and every cut of the file still opens and
// says where it is damaged.
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "recording/parser.hpp"
#include "recording/reader.hpp"
#include "session/session.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/exploring_session.hpp"
#include "tests/support/model_snapshot.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/scanned_replay.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::test;

namespace {

class Replay : public ExploringSessionFile {
protected:
    Session session;
};

} // namespace

TEST_F(Replay, SeekShowsTheStateDecodingUpToThatPointGives)
{
    ASSERT_TRUE(openScannedReplay(session, path));
    ReplayLink *replay = session.replay();
    // Forwards, backwards, to the same point twice, to the end and back.
    const uint64_t targets[] = {1000000, 3000000, 250000, 250000, 4000000, 0, 2050010, 2050020, 2050030, 1500000};
    for (uint64_t target : targets) {
        replay->seek(target);
        replay->finishSeek();
        EXPECT_EQ(replay->positionUs(), target);
        EXPECT_EQ(snapshotOf(session.models()), stateDecodedUpTo(chunks, target)) << "at " << target << " us";
    }
    // Beyond the end is the end.
    replay->seek(chunks.back().timeUs + 5000000);
    EXPECT_EQ(replay->positionUs(), chunks.back().timeUs);
    replay->jumpToStart();
    replay->jumpToEnd();
    replay->finishSeek();
    EXPECT_EQ(snapshotOf(session.models()), stateDecodedUpTo(chunks, chunks.back().timeUs));
    EXPECT_TRUE(session.models().map().goal().has_value());
    replay->jumpToStart();
    EXPECT_EQ(snapshotOf(session.models()), stateDecodedUpTo(chunks, 0));
    EXPECT_FALSE(session.models().map().robot().has_value());
}

TEST_F(Replay, StepReplaysOneReceivedMessageAtATime)
{
    ASSERT_TRUE(openScannedReplay(session, path));
    ReplayLink *replay = session.replay();
    replay->stepToNextMessage();
    EXPECT_EQ(session.models().robot().mode(), RobotMode::Autonomous);
    // The first mode report of a session: the robot waits in the start area
    // (docs/pose-estimation.md).
    ASSERT_TRUE(session.models().map().robot().has_value());
    EXPECT_EQ(*session.models().map().robot(), QPoint(17, 16));
    replay->stepToNextMessage();
    ASSERT_TRUE(session.models().map().robot().has_value());
    EXPECT_EQ(*session.models().map().robot(), QPoint(16, 16));
    EXPECT_EQ(session.models().map().count(CellState::Drivable), 0);
    EXPECT_EQ(replay->positionUs(), chunks[1].timeUs);
}

TEST_F(Replay, PauseStopsTheClock)
{
    ASSERT_TRUE(openScannedReplay(session, path));
    ReplayLink *replay = session.replay();
    replay->setSpeed(1);
    replay->play();
    spin(300);
    replay->pause();
    const uint64_t paused = replay->positionUs();
    EXPECT_GT(paused, 0u);
    spin(200);
    EXPECT_EQ(replay->positionUs(), paused);
}

TEST_F(Replay, EveryCutOfTheFileOpensReplaysWhatCameBeforeAndReportsTheDamage)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray whole = file.readAll();
    const auto intact = ronny::recording::parseRecording(reinterpret_cast<const uint8_t *>(whole.constData()),
                                                         static_cast<std::size_t>(whole.size()));
    ASSERT_TRUE(intact.damage.empty());
    const uint64_t firstRecord = intact.records.front().fileOffset;
    const QString cutPath = dir.filePath(QStringLiteral("cut.ronnyrec"));
    for (qsizetype cut = 0; cut < whole.size(); cut += 1) {
        QFile out(cutPath);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
        out.write(whole.left(cut));
        out.close();
        QString error;
        auto timeline = ReplayTimeline::load(cutPath, &error);
        if (static_cast<uint64_t>(cut) < firstRecord / 2) {
            EXPECT_FALSE(timeline.has_value()) << "cut at " << cut;
            EXPECT_FALSE(error.isEmpty());
            continue;
        }
        if (static_cast<uint64_t>(cut) < firstRecord) {
            // The header is whole, its copy (format version 2) cut.
            ASSERT_TRUE(timeline.has_value()) << "cut at " << cut << ": " << error.toStdString();
            EXPECT_EQ(timeline->damage().size(), static_cast<std::size_t>(cut) > firstRecord / 2 ? 1u : 0u) << "cut at " << cut;
            continue;
        }
        ASSERT_TRUE(timeline.has_value()) << "cut at " << cut << ": " << error.toStdString();
        // The records wholly before the cut, and a report of the cut one.
        std::size_t complete = 0;
        while (complete < intact.records.size() &&
               (complete + 1 == intact.records.size() ? static_cast<uint64_t>(whole.size())
                                                      : intact.records[complete + 1].fileOffset) <= static_cast<uint64_t>(cut)) {
            ++complete;
        }
        const bool atBoundary = complete == intact.records.size() ||
                                intact.records[complete].fileOffset == static_cast<uint64_t>(cut);
        if (atBoundary) {
            EXPECT_TRUE(timeline->damage().empty()) << "cut at " << cut;
        } else {
            ASSERT_EQ(timeline->damage().size(), 1u) << "cut at " << cut;
            EXPECT_EQ(timeline->damage().front().offset, intact.records[complete].fileOffset);
        }
    }
}

TEST(ReplayTimes, ATimeOf2To64AndATimeGoingBackwardsNeitherStallNorReorderTheReplay)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("times.ronnyrec"));
    // Squares side by side inside the maze's area (the pose estimate refuses
    // any other as impossible).
    const std::vector<TimedChunk> chunks = {
        {ronny::recording::Direction::Received, 1000, positionFrame(10, 10)},
        {ronny::recording::Direction::Received, UINT64_MAX, positionFrame(10, 11)},
        {ronny::recording::Direction::Received, 500, positionFrame(10, 12)}};
    writeSession(path, chunks);
    Session session;
    ASSERT_TRUE(openScannedReplay(session, path));
    ReplayLink *replay = session.replay();
    // The pause before the second is played as one minute; the third, recorded
    // "earlier", plays right after it.
    EXPECT_EQ(replay->durationUs(), 1000u + 60000000u);
    EXPECT_EQ(replay->timeline().eventCount(), 3u);
    replay->seek(1000);
    EXPECT_EQ(replay->eventsReplayed(), 1u);
    EXPECT_EQ(*session.models().map().robot(), QPoint(10, 10));
    replay->seek(1000u + 60000000u - 1);
    EXPECT_EQ(replay->eventsReplayed(), 1u);
    replay->jumpToEnd();
    EXPECT_EQ(replay->eventsReplayed(), 3u);
    EXPECT_EQ(*session.models().map().robot(), QPoint(10, 12));
}
