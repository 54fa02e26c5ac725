// Replaying a session recording: seeking shows the state decoding up to that
// point gives, a damaged or cut file still opens and says where it is
// damaged, and the replay drives nothing.
#include <QCoreApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QMimeData>
#include <QUrl>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "model_snapshot.hpp"
#include "recording/writer.hpp"
#include "station/command_line.hpp"
#include "station/main_window.hpp"
#include "station_test_support.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::station::test;
using ronny::recording::Direction;

namespace {

constexpr uint64_t kStepUs = 100000; // one record every 0.1 s

struct TimedChunk {
    Direction direction;
    uint64_t timeUs;
    QByteArray bytes;
};

// A session of a robot exploring: mode, positions, squares, walls, sensor
// relays and odometry, and a drive command the station sent.
std::vector<TimedChunk> exploringSession()
{
    std::vector<TimedChunk> chunks;
    uint64_t t = 50000;
    chunks.push_back({Direction::Received, t, autonomousFrame()});
    for (int step = 0; step < 40; ++step) {
        t += kStepUs;
        const int x = 16 - step % 8;
        const int y = 16 + step / 8;
        const uint16_t mm[RONNY_IR_COUNT] = {static_cast<uint16_t>(100 + step), 150, 0, 65535,
                                             static_cast<uint16_t>(300 - step)};
        chunks.push_back({Direction::Received, t, positionFrame(x, y) + squareFrame(x, y) + wallFrame(x, y + 1)});
        chunks.push_back({Direction::Received, t + 10, relayFrame(mm) + odometryFrame(40 + step, step % 3)});
        if (step == 20) {
            chunks.push_back({Direction::Sent, t + 20, manualFrame()});
            chunks.push_back({Direction::Received, t + 30, goalFrame(x, y)});
        }
    }
    return chunks;
}

void writeSession(const QString &path, const std::vector<TimedChunk> &chunks)
{
    ronny::recording::SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/test"}, {"baud", "115200"}};
    ronny::recording::Writer writer(path.toStdString(), header, ronny::recording::Writer::Mode::Replace);
    for (const TimedChunk &chunk : chunks) {
        ASSERT_TRUE(writer.appendAt(chunk.direction, chunk.timeUs,
                                    reinterpret_cast<const uint8_t *>(chunk.bytes.constData()),
                                    static_cast<std::size_t>(chunk.bytes.size())));
    }
}

// The reference: the robot's bytes up to timeUs through a fresh decoder into
// fresh models.
std::string stateDecodedUpTo(const std::vector<TimedChunk> &chunks, uint64_t timeUs)
{
    ronny::Decoder decoder(RONNY_DIALECT_STANDARD);
    std::vector<ronny::Event> events;
    for (const TimedChunk &chunk : chunks) {
        if (chunk.direction == Direction::Received && chunk.timeUs <= timeUs) {
            decoder.feed(reinterpret_cast<const uint8_t *>(chunk.bytes.constData()),
                         static_cast<std::size_t>(chunk.bytes.size()), events);
        }
    }
    StationModels models;
    models.apply(received(events));
    return snapshotOf(models);
}

class Replay : public ::testing::Test {
protected:
    void SetUp() override
    {
        ASSERT_TRUE(dir.isValid());
        path = dir.filePath(QStringLiteral("session.ronnyrec"));
        chunks = exploringSession();
        writeSession(path, chunks);
        window = std::make_unique<MainWindow>(settings.settings());
    }

    QTemporaryDir dir;
    QString path;
    std::vector<TimedChunk> chunks;
    TemporarySettings settings;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(Replay, OpensPausedAtTheStartWithSendingDisabled)
{
    ASSERT_TRUE(window->session().openReplay(path));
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
}

TEST_F(Replay, SeekShowsTheStateDecodingUpToThatPointGives)
{
    ASSERT_TRUE(window->session().openReplay(path));
    ReplayLink *replay = window->session().replay();
    // Forwards, backwards, to the same point twice, to the end and back.
    const uint64_t targets[] = {1000000, 3000000, 250000, 250000, 4000000, 0, 2050010, 2050020, 2050030, 1500000};
    for (uint64_t target : targets) {
        replay->seek(target);
        EXPECT_EQ(replay->positionUs(), target);
        EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, target)) << "at " << target << " us";
    }
    // Beyond the end is the end.
    replay->seek(chunks.back().timeUs + 5000000);
    EXPECT_EQ(replay->positionUs(), chunks.back().timeUs);
    replay->jumpToStart();
    replay->jumpToEnd();
    EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, chunks.back().timeUs));
    EXPECT_TRUE(window->session().models().map().goal().has_value());
    replay->jumpToStart();
    EXPECT_EQ(snapshotOf(window->session().models()), stateDecodedUpTo(chunks, 0));
    EXPECT_FALSE(window->session().models().map().robot().has_value());
}

TEST_F(Replay, StepReplaysOneReceivedMessageAtATime)
{
    ASSERT_TRUE(window->session().openReplay(path));
    ReplayLink *replay = window->session().replay();
    replay->stepToNextMessage();
    EXPECT_EQ(window->session().models().robot().mode(), RobotMode::Autonomous);
    EXPECT_FALSE(window->session().models().map().robot().has_value());
    replay->stepToNextMessage();
    ASSERT_TRUE(window->session().models().map().robot().has_value());
    EXPECT_EQ(*window->session().models().map().robot(), QPoint(16, 16));
    EXPECT_EQ(window->session().models().map().count(CellState::Drivable), 0);
    EXPECT_EQ(replay->positionUs(), chunks[1].timeUs);
}

TEST_F(Replay, PlayingAtHighSpeedReachesTheEndAndStops)
{
    ASSERT_TRUE(window->session().openReplay(path));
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

TEST_F(Replay, PauseStopsTheClock)
{
    ASSERT_TRUE(window->session().openReplay(path));
    ReplayLink *replay = window->session().replay();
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
        if (static_cast<uint64_t>(cut) < firstRecord) {
            EXPECT_FALSE(timeline.has_value()) << "cut at " << cut;
            EXPECT_FALSE(error.isEmpty());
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

TEST_F(Replay, ACutFileOpensInTheWindowAndShowsTheDamageWithItsOffset)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadWrite));
    const qint64 cutAt = file.size() * 2 / 3 + 5;
    ASSERT_TRUE(file.resize(cutAt));
    file.close();
    const auto damaged = ronny::recording::readRecordingFile(path.toStdString());
    ASSERT_EQ(damaged.damage.size(), 1u);

    ASSERT_TRUE(window->session().openReplay(path));
    window->session().replay()->jumpToEnd();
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

TEST(ReplayCommandLine, ReplayOptionAndItsConflicts)
{
    const auto parsed = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--replay"), QStringLiteral("a.ronnyrec")});
    ASSERT_TRUE(parsed.run);
    EXPECT_EQ(parsed.options.replay, QStringLiteral("a.ronnyrec"));
    const auto both = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--replay"), QStringLiteral("a"),
                                        QStringLiteral("--port"), QStringLiteral("/dev/x")});
    EXPECT_FALSE(both.run);
    EXPECT_EQ(both.exitCode, 2);
    const auto noRecord = parseCommandLine({QStringLiteral("ronny-station"), QStringLiteral("--no-record")});
    ASSERT_TRUE(noRecord.run);
    EXPECT_FALSE(noRecord.options.record);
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
