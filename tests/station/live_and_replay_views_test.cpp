// The window's protocol inspector and sensor plot are fed live (both
// directions) and rebuilt in replay, each event at its session time.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "link/replay_link.hpp"
#include "recording/writer.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/log_cells.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/scanned_replay.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

TEST(ProtocolInspector, FedLiveBothWaysAndRebuiltInReplay)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    PtyPair robot;
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    // The station's requests for the robot's settings and phase, sent on opening.
    const int opening = openingRequestRows();
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == opening; }));
    robot.write(positionFrame(1, 2));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == opening + 1; }));
    window.tuningPanel()->calibrateButton()->click();
    // The sent frame comes back decoded from the link, as a recording has it.
    ASSERT_TRUE(waitUntil([&] { return window.session().models().log().rowCount() == opening + 2; }));
    EXPECT_EQ(cell(window.session().models().log(), opening + 1, ProtocolLog::DirectionColumn), QStringLiteral("tx"));

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.ronnyrec"));
    {
        ronny::recording::SessionHeader header;
        header.link = "serial";
        ronny::recording::Writer writer(path.toStdString(), header);
        const QByteArray rx = positionFrame(1, 1) + wallFrame(2, 2);
        const QByteArray tx = manualFrame();
        writer.appendAt(ronny::recording::Direction::Received, 1000000, reinterpret_cast<const uint8_t *>(rx.constData()),
                        static_cast<std::size_t>(rx.size()));
        writer.appendAt(ronny::recording::Direction::Sent, 2000000, reinterpret_cast<const uint8_t *>(tx.constData()),
                        static_cast<std::size_t>(tx.size()));
    }
    ASSERT_TRUE(openScannedReplay(window.session(), path));
    EXPECT_EQ(window.session().models().log().rowCount(), 0);
    window.session().replay()->jumpToEnd();
    ASSERT_EQ(window.session().models().log().rowCount(), 3);
    EXPECT_EQ(cell(window.session().models().log(), 2, ProtocolLog::DirectionColumn), QStringLiteral("tx"));
    EXPECT_EQ(cell(window.session().models().log(), 2, ProtocolLog::TimeColumn), QStringLiteral("2.000"));
    window.session().replay()->seek(1500000);
    EXPECT_EQ(window.session().models().log().rowCount(), 2);
}

TEST(SensorHistory, TheWindowFeedsThePlotLiveAndInReplay)
{
    QTemporaryDir dir;
    TemporarySettings settings;
    MainWindow window(settings.settings());
    SensorPlotPanel *panel = window.sensorPlotPanel();
    panel->pauseButton()->click();
    EXPECT_TRUE(panel->plot()->isFrozen());
    panel->pauseButton()->click();
    EXPECT_FALSE(panel->plot()->isFrozen());
    panel->seriesToggle(2)->click();
    EXPECT_FALSE(panel->plot()->isSeriesVisible(2));

    // Live: a relay from the robot becomes a point.
    PtyPair robot;
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    const uint16_t mm[RONNY_IR_COUNT] = {140, 150, 160, 170, 400};
    robot.write(relayFrame(mm));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().history().series(0).size() == 1; }));
    EXPECT_EQ(window.session().models().history().series(4).front().y(), 400);

    // Replay: every point at its recorded time, rebuilt when seeking back.
    const QString path = dir.filePath(QStringLiteral("relays.ronnyrec"));
    {
        ronny::recording::SessionHeader header;
        header.link = "serial";
        ronny::recording::Writer writer(path.toStdString(), header);
        for (int i = 1; i <= 10; ++i) {
            const QByteArray frame = relayFrame(mm) + odometryFrame(10, 0);
            writer.appendAt(ronny::recording::Direction::Received, static_cast<uint64_t>(i) * 500000,
                            reinterpret_cast<const uint8_t *>(frame.constData()), static_cast<std::size_t>(frame.size()));
        }
    }
    ASSERT_TRUE(openScannedReplay(window.session(), path));
    EXPECT_TRUE(window.session().models().history().isEmpty());
    window.session().replay()->jumpToEnd();
    ASSERT_EQ(window.session().models().history().series(0).size(), 10u);
    EXPECT_DOUBLE_EQ(window.session().models().history().series(0).back().x(), 5.0);
    EXPECT_DOUBLE_EQ(window.session().models().history().valueAt(SensorHistory::kDrivenSeries, 5.0), 100);
    window.session().replay()->seek(2000000);
    EXPECT_EQ(window.session().models().history().series(0).size(), 4u);
    window.session().replay()->jumpToStart();
    EXPECT_TRUE(window.session().models().history().isEmpty());
}
