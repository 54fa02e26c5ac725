// A seek over much of a big recording is done in slices with the event loop
// running between them: the window keeps handling events (a 5 ms timer keeps
// firing), the seek bar is at the new position at once, the clock says how
// far the seek is and Step waits; at the end the models show exactly what a
// seek done in one go shows. A new seek meanwhile takes over (backwards: the
// models start again), play waits for the seek and goes on from its
// position, and closing the replay mid-seek stops it.
#include <QTemporaryDir>
#include <QTimer>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "session/session.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/long_session.hpp"
#include "tests/support/model_snapshot.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/sanitized_build.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::station;
using namespace ronny::test;

namespace {

// About four minutes at the full link rate, some 450,000 messages (220
// batches). A third of that in the sanitizer build: the code runs several
// times slower there, so each seek still takes many 1 ms slices, and the
// release build seeks through the whole.
constexpr qint64 kSeekRecordingBytes = (kSanitizedBuild ? 1 : 3) * 1000 * 1000;
constexpr int kSeekTimeoutMs = 120000;

class ReplaySeekInSlices : public ::testing::Test {
protected:
    void SetUp() override
    {
        path = dir.filePath(QStringLiteral("big.ronnyrec"));
        writeFullLinkSession(path, kSeekRecordingBytes);
        window = std::make_unique<MainWindow>(settings.settings());
        window->show();
        ASSERT_TRUE(openScannedReplay(window->session(), path, kSeekTimeoutMs));
        replay = window->session().replay();
        // Slices of 1 ms (a few batches each): every seek below takes many
        // of them however fast the machine.
        replay->setSeekSliceMs(1);
        ticker.setInterval(5);
        QObject::connect(&ticker, &QTimer::timeout, [this] { ++ticks; });
        QObject::connect(replay, &ReplayLink::seekProgress, [this](int percent) { progress.push_back(percent); });
        ticker.start();
    }

    // What a seek to timeUs done in one go shows, in a session of its own.
    std::string stateAfterOneGoSeek(uint64_t timeUs)
    {
        Session other;
        EXPECT_TRUE(openScannedReplay(other, path, kSeekTimeoutMs));
        other.replay()->seek(timeUs);
        other.replay()->finishSeek();
        return snapshotOf(other.models());
    }

    bool waitForSeek() { return waitUntil([this] { return !replay->isSeeking(); }, kSeekTimeoutMs); }
    QString clockText() const { return window->replayControls()->clockLabel()->text(); }

    QTemporaryDir dir;
    QString path;
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
    ReplayLink *replay = nullptr;
    QTimer ticker;
    int ticks = 0;
    std::vector<int> progress;
};

} // namespace

TEST_F(ReplaySeekInSlices, TheWindowAnswersDuringALongSeekAndEndsWhereAOneGoSeekEnds)
{
    window->replayControls()->endButton()->click();
    ASSERT_TRUE(replay->isSeeking());
    EXPECT_EQ(replay->positionUs(), replay->durationUs());
    EXPECT_EQ(window->replayControls()->slider()->value(), window->replayControls()->slider()->maximum());
    EXPECT_LT(replay->eventsReplayed(), replay->timeline().eventCount());

    const int ticksBefore = ticks;
    ASSERT_TRUE(waitUntil([this] { return !progress.empty(); }, kSeekTimeoutMs));
    EXPECT_TRUE(clockText().contains(QStringLiteral("seeking")));
    EXPECT_FALSE(window->replayControls()->stepButton()->isEnabled());
    ASSERT_TRUE(waitForSeek());
    EXPECT_GT(ticks, ticksBefore);
    EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
    EXPECT_LT(progress.back(), 100);

    EXPECT_EQ(replay->eventsReplayed(), replay->timeline().eventCount());
    EXPECT_FALSE(clockText().contains(QStringLiteral("seeking")));
    EXPECT_TRUE(window->replayControls()->stepButton()->isEnabled());
    EXPECT_EQ(snapshotOf(window->session().models()), stateAfterOneGoSeek(replay->durationUs()));
}

TEST_F(ReplaySeekInSlices, ASeekDuringASeekTakesOverBackwardsAndForwards)
{
    const uint64_t end = replay->durationUs();
    replay->seek(end * 3 / 4);
    // Half way there: past end / 8.
    ASSERT_TRUE(waitUntil([this] { return !progress.empty() && progress.back() >= 50; }, kSeekTimeoutMs));
    ASSERT_TRUE(replay->isSeeking());
    // Back, behind what was delivered: the models start again.
    int rewinds = 0;
    QObject::connect(replay, &ReplayLink::rewound, [&rewinds] { ++rewinds; });
    replay->seek(end / 8);
    EXPECT_EQ(rewinds, 1);
    EXPECT_EQ(replay->positionUs(), end / 8);
    ASSERT_TRUE(waitForSeek());
    EXPECT_EQ(snapshotOf(window->session().models()), stateAfterOneGoSeek(end / 8));

    // Back again, but only behind the position shown, not behind what the
    // seek had delivered: no rewind, the seek just stops earlier.
    replay->seek(end / 2);
    ASSERT_TRUE(replay->isSeeking());
    replay->seek(end * 5 / 16);
    ASSERT_TRUE(waitForSeek());
    EXPECT_EQ(rewinds, 1);
    EXPECT_EQ(snapshotOf(window->session().models()), stateAfterOneGoSeek(end * 5 / 16));

    // Forwards twice, the second while the first is under way: no rewind.
    replay->seek(end / 2);
    replay->seek(end * 5 / 8);
    ASSERT_TRUE(waitForSeek());
    EXPECT_EQ(rewinds, 1);
    EXPECT_EQ(snapshotOf(window->session().models()), stateAfterOneGoSeek(end * 5 / 8));
}

TEST_F(ReplaySeekInSlices, PlayWaitsForTheSeekAndStepIsIgnoredMeanwhile)
{
    const uint64_t target = replay->durationUs() / 2;
    replay->seek(target);
    ASSERT_TRUE(replay->isSeeking());
    const std::size_t replayedBefore = replay->eventsReplayed();
    replay->stepToNextMessage(); // ignored: the seek goes on
    EXPECT_EQ(replay->eventsReplayed(), replayedBefore);
    EXPECT_TRUE(replay->isSeeking());

    replay->play();
    spin(50);
    if (replay->isSeeking()) {
        EXPECT_EQ(replay->positionUs(), target); // the play has not moved it
    }
    ASSERT_TRUE(waitForSeek());
    ASSERT_TRUE(waitUntil([&] { return replay->positionUs() > target; }));
    // It went on from the seek's position at the replay's speed, not by the
    // time the seek took.
    EXPECT_LT(replay->positionUs(), target + 2000000);
    replay->pause();
}

TEST_F(ReplaySeekInSlices, ClosingDuringASeekStopsIt)
{
    replay->seek(replay->durationUs());
    ASSERT_TRUE(replay->isSeeking());
    int batchesAfterClose = 0;
    window->session().close();
    EXPECT_EQ(window->session().replay(), nullptr);
    QObject::connect(&window->session().models().log(), &QAbstractItemModel::rowsInserted,
                     [&batchesAfterClose] { ++batchesAfterClose; });
    spin(200);
    EXPECT_EQ(batchesAfterClose, 0);
    EXPECT_FALSE(window->replayControls()->isAttached());
}
