// A big recording is read through on a thread of its own when it opens: the
// window keeps handling events meanwhile (a 10 ms timer keeps firing), the
// replay bar says how far the reading is and is disabled, and the length and
// marks appear when it ends. Opening another file or closing during the
// reading stops it: what the next file shows is that file's alone, and
// nothing of the stopped reading arrives later.
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "link/replay_timeline.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/long_session.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

namespace {

// Big enough that reading it takes a second or two in the sanitizer build
// (about 90 s of session: two mode changes), small enough to write at once.
constexpr qint64 kBigBytes = 1000 * 1000;

class ReplayScanInWindow : public ::testing::Test {
protected:
    void SetUp() override
    {
        bigPath = dir.filePath(QStringLiteral("big.ronnyrec"));
        writeFullLinkSession(bigPath, kBigBytes);
        window = std::make_unique<MainWindow>(settings.settings());
        window->show();
    }

    QString clockText() const { return window->replayControls()->clockLabel()->text(); }

    QTemporaryDir dir;
    QString bigPath;
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

// The marks as (kind, time) pairs, for comparing two replays' bars.
std::vector<std::pair<int, uint64_t>> markTimes(const std::vector<ReplayMark> &marks)
{
    std::vector<std::pair<int, uint64_t>> times;
    for (const ReplayMark &mark : marks) {
        times.emplace_back(static_cast<int>(mark.kind), mark.timeUs);
    }
    return times;
}

} // namespace

TEST_F(ReplayScanInWindow, TheWindowAnswersWhileABigRecordingIsReadAndTheBarFillsInAtTheEnd)
{
    QElapsedTimer sinceTick;
    qint64 longestGapMs = 0;
    int ticksWhileReading = 0;
    QTimer ticker;
    ticker.setInterval(10);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
        longestGapMs = std::max(longestGapMs, sinceTick.restart());
        ++ticksWhileReading;
    });
    std::vector<QString> progressTexts;

    QElapsedTimer reading;
    reading.start();
    sinceTick.start();
    ticker.start();
    ASSERT_TRUE(window->session().openReplay(bigPath));
    ReplayLink *replay = window->session().replay();
    ASSERT_NE(replay, nullptr);
    ASSERT_FALSE(replay->isScanned()) << "the file was read before openReplay returned";
    const auto *controls = window->replayControls();
    EXPECT_FALSE(controls->playButton()->isEnabled());
    EXPECT_FALSE(controls->slider()->isEnabled());
    QObject::connect(replay, &ReplayLink::scanProgress, [&] { progressTexts.push_back(clockText()); });
    progressTexts.push_back(clockText());
    // Play and seek wait for the reading: nothing moves yet.
    replay->play();
    replay->seek(5000000);
    EXPECT_FALSE(replay->isPlaying());
    EXPECT_EQ(replay->eventsReplayed(), 0u);

    ASSERT_TRUE(waitUntil([replay] { return replay->isScanned(); }, 60000));
    const qint64 readingMs = reading.elapsed();
    ticker.stop();
    std::printf("read %lld bytes in %lld ms; the GUI thread's longest gap meanwhile %lld ms (%d ticks)\n",
                static_cast<long long>(kBigBytes), static_cast<long long>(readingMs),
                static_cast<long long>(longestGapMs), ticksWhileReading);
    // The reading did not happen inside openReplay (isScanned() was false
    // when it returned, and the result can only arrive through this thread's
    // event loop), so the window answered meanwhile. How well is a figure,
    // printed above, not asserted: a Release build reads this file in tens
    // of ms, the sanitizer build in about a second.
    ASSERT_FALSE(progressTexts.empty());
    for (const QString &text : progressTexts) {
        EXPECT_TRUE(text.startsWith(QStringLiteral("reading the recording... ")) && text.endsWith(QStringLiteral(" %")))
            << text.toStdString();
    }

    // Now the bar is the file's: its length, its marks, its controls.
    const std::optional<ReplayTimeline> alone = ReplayTimeline::load(bigPath, nullptr);
    ASSERT_TRUE(alone.has_value());
    EXPECT_EQ(replay->durationUs(), alone->durationUs());
    EXPECT_EQ(replay->timeline().eventCount(), alone->eventCount());
    EXPECT_GE(alone->marks().size(), 2u); // a mode change each minute
    EXPECT_EQ(markTimes(controls->slider()->marks()), markTimes(alone->marks()));
    EXPECT_EQ(controls->slider()->maximum(), static_cast<int>(alone->durationUs() / 1000));
    EXPECT_TRUE(controls->playButton()->isEnabled());
    EXPECT_TRUE(controls->slider()->isEnabled());
    EXPECT_TRUE(clockText().startsWith(QStringLiteral("0:00.0 / "))) << clockText().toStdString();
    replay->seek(5000000);
    EXPECT_GT(replay->eventsReplayed(), 0u);
}

TEST_F(ReplayScanInWindow, AnotherOpenOrACloseDuringTheReadingStopsItAndNothingOfItArrivesLater)
{
    const QString sample = QStringLiteral(RONNY_TEST_SAMPLE_RECORDING);
    const std::optional<ReplayTimeline> sampleAlone = ReplayTimeline::load(sample, nullptr);
    ASSERT_TRUE(sampleAlone.has_value());

    // Another file opened while the big one is read: the sample's bar only.
    ASSERT_TRUE(window->session().openReplay(bigPath));
    ASSERT_TRUE(waitUntil([this] { return window->session().replay()->scanPercent() > 0; }, 30000));
    ASSERT_FALSE(window->session().replay()->isScanned());
    ASSERT_TRUE(openScannedReplay(window->session(), sample));
    const auto check = [&] {
        ReplayLink *replay = window->session().replay();
        ASSERT_NE(replay, nullptr);
        EXPECT_EQ(replay->path(), sample);
        EXPECT_EQ(replay->durationUs(), sampleAlone->durationUs());
        EXPECT_EQ(markTimes(window->replayControls()->slider()->marks()), markTimes(sampleAlone->marks()));
        EXPECT_EQ(window->replayControls()->slider()->maximum(), static_cast<int>(sampleAlone->durationUs() / 1000));
    };
    check();
    spin(300); // a stopped reading's results would land here
    check();

    // Closed while reading: no replay, no bar, and nothing lands afterwards.
    ASSERT_TRUE(window->session().openReplay(bigPath));
    spin(50);
    window->session().close();
    EXPECT_EQ(window->session().replay(), nullptr);
    spin(300);
    EXPECT_EQ(window->session().replay(), nullptr);
    EXPECT_EQ(window->replayControls()->clockLabel()->text(), QStringLiteral("No replay"));
    EXPECT_FALSE(window->replayControls()->playButton()->isEnabled());

    // And the window closes with a reading under way (the fixture ends it).
    ASSERT_TRUE(window->session().openReplay(bigPath));
}
