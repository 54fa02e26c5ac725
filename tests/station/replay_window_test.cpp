// Replaying a session recording in the window: it opens paused with sending
// disabled, plays to the end with the controls following, shows a cut file's
// damage, refuses what is no recording and replays a file dropped on it.
#include <QDateTime>
#include <QFileInfo>
#include <QCoreApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QMimeData>
#include <QTemporaryDir>
#include <QUrl>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "recording/reader.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/exploring_session.hpp"
#include "tests/support/model_snapshot.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

namespace {

class Replay : public ExploringSessionFile {
protected:
    void SetUp() override
    {
        ExploringSessionFile::SetUp();
        window = std::make_unique<MainWindow>(settings.settings());
    }

    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(Replay, OpensPausedAtTheStartWithSendingDisabled)
{
    ASSERT_TRUE(openScannedReplay(window->session(), path));
    ReplayLink *replay = window->session().replay();
    ASSERT_NE(replay, nullptr);
    EXPECT_EQ(replay->state(), LinkState::Open);
    EXPECT_FALSE(replay->isPlaying());
    EXPECT_EQ(replay->positionUs(), 0u);
    EXPECT_EQ(replay->durationUs(), chunks.back().timeUs);
    EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, 0));
    EXPECT_FALSE(window->teleop().blockedReason().isEmpty());
    EXPECT_FALSE(window->tuningPanel()->calibrateButton()->isEnabled());
    EXPECT_TRUE(window->replayControls()->playButton()->isEnabled());
    EXPECT_TRUE(window->replayControls()->damageLabel()->text().isEmpty());
    // The Robot field says what is replayed: the file and when its session started.
    const QString robot = window->connectionBar()->portText();
    EXPECT_TRUE(robot.contains(QFileInfo(path).fileName())) << robot.toStdString();
    const QDateTime started = QDateTime::fromMSecsSinceEpoch(replay->timeline().header().startUnixUs / 1000);
    EXPECT_TRUE(robot.contains(started.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")))) << robot.toStdString();
}

TEST_F(Replay, ClosedTheRobotFieldNoLongerOffersTheReplayAsAPort)
{
    window->connectionBar()->setPortText(QStringLiteral("/dev/rfcomm0"));
    ASSERT_TRUE(openScannedReplay(window->session(), path));
    const QString replayed = window->connectionBar()->portText();
    ASSERT_TRUE(replayed.contains(QFileInfo(path).fileName()));
    window->session().close();
    QCoreApplication::processEvents();
    // Open now opens a robot, not a port named after the replayed file.
    EXPECT_FALSE(window->connectionBar()->portText().contains(QFileInfo(path).fileName()))
        << window->connectionBar()->portText().toStdString();
}

TEST_F(Replay, PlayingAtHighSpeedReachesTheEndAndStops)
{
    ASSERT_TRUE(openScannedReplay(window->session(), path));
    ReplayLink *replay = window->session().replay();
    replay->setSpeed(1000); // clamped to the fastest
    EXPECT_EQ(replay->speed(), ReplayLink::kMaxSpeed);
    replay->play();
    EXPECT_TRUE(replay->isPlaying());
    EXPECT_EQ(window->replayControls()->playButton()->text(), QStringLiteral("Pause"));
    ASSERT_TRUE(waitUntil([&] { return !replay->isPlaying(); }, 5000));
    EXPECT_EQ(replay->positionUs(), replay->durationUs());
    EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, chunks.back().timeUs));
    EXPECT_EQ(window->replayControls()->clockLabel()->text(), QStringLiteral("0:04.0 / 0:04.0"));
}

TEST_F(Replay, ACutFileOpensInTheWindowAndShowsTheDamageWithItsOffset)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadWrite));
    const qint64 cutAt = file.size() * 2 / 3 + 5;
    ASSERT_TRUE(file.resize(cutAt));
    file.close();
    const auto damaged = ronny::recording::readRecordingFile(path.toStdString());
    ASSERT_EQ(damaged.damage.size(), 1u);

    ASSERT_TRUE(openScannedReplay(window->session(), path));
    window->session().replay()->jumpToEnd();
    window->session().replay()->finishSeek();
    EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, damaged.records.back().timeUs));
    const QString shown = window->replayControls()->damageLabel()->text();
    EXPECT_TRUE(shown.contains(QStringLiteral("damaged at byte %1").arg(damaged.damage.front().offset)))
        << shown.toStdString();
}

TEST_F(Replay, AFileThatIsNoRecordingIsRefusedWithTheReason)
{
    const QString other = dir.filePath(QStringLiteral("notes.txt"));
    QFile file(other);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("just some text\n");
    file.close();
    EXPECT_FALSE(window->session().openReplay(other));
    EXPECT_EQ(window->session().replay(), nullptr);
    EXPECT_TRUE(window->connectionBar()->statusText().contains(QStringLiteral("not a Ronny recording")))
        << window->connectionBar()->statusText().toStdString();
    EXPECT_FALSE(window->session().openReplay(dir.filePath(QStringLiteral("missing.ronnyrec"))));
}

TEST_F(Replay, ARecordingDroppedOnTheWindowIsReplayed)
{
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window.get(), &drop);
    ASSERT_NE(window->session().replay(), nullptr);
    EXPECT_EQ(window->session().replay()->path(), path);
    EXPECT_FALSE(window->replayControls()->isHidden());
}
