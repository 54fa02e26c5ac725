// When the robot's port goes away: the station says so, keeps everything on
// screen, reconnects by itself and drives again over the new peer.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "session/command_frames.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/stable_port_name.hpp"
#include "tests/support/temporary_settings.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::model;
using namespace ronny::station;
using namespace ronny::test;

TEST(LinkLoss, StationShowsItKeepsStateAndReconnects)
{
    TemporarySettings settings;
    MainWindow window(settings.settings());
    window.show();
    StablePortName port;
    auto robot = std::make_unique<PtyPair>();
    port.pointAt(robot->slavePath());
    window.session().openSerial(port.path(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));

    const uint16_t mm[RONNY_IR_COUNT] = {100, 110, 120, 130, 400};
    robot->write(squareFrame(16, 16) + wallFrame(16, 15) + positionFrame(16, 16) + relayFrame(mm) +
                 odometryFrame(40, 0));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().totalDistanceMm() == 40; }));
    // The peer goes away in the middle of a frame.
    robot->write(positionFrame(15, 16).left(2));
    spin(50);
    robot->close();
    port.remove();

    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Lost; }, 3000));
    EXPECT_TRUE(window.connectionBar()->statusText().contains(QStringLiteral("lost"))) 
        << window.connectionBar()->statusText().toStdString();
    EXPECT_EQ(window.linkStatusBar()->stateText(), QStringLiteral("Link: lost"));
    // Nothing decoded before the loss is forgotten; the cut frame is counted.
    EXPECT_EQ(window.session().models().map().cell(QPoint(16, 16)), CellState::Drivable);
    EXPECT_EQ(window.session().models().map().cell(QPoint(16, 15)), CellState::Wall);
    EXPECT_EQ(window.session().models().map().robot(), QPoint(16, 16));
    EXPECT_EQ((*window.session().models().robot().distances())[4], 400);
    EXPECT_EQ(window.session().models().stats().totals().errors[RONNY_ERROR_TRUNCATED], 1);
    spin(600); // a few failed attempts while no peer is there
    EXPECT_EQ(window.session().link()->state(), LinkState::Lost);

    // A new peer appears under the same name.
    auto newRobot = std::make_unique<PtyPair>();
    port.pointAt(newRobot->slavePath());
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }, 6000))
        << window.connectionBar()->statusText().toStdString();
    EXPECT_TRUE(window.connectionBar()->statusText().contains(QStringLiteral("Reconnected")));
    newRobot->write(wallFrame(14, 16) + odometryFrame(10, 0));
    ASSERT_TRUE(waitUntil([&] { return window.session().models().robot().totalDistanceMm() == 50; }));
    EXPECT_EQ(window.session().models().map().cell(QPoint(14, 16)), CellState::Wall);
    EXPECT_EQ(window.session().models().map().cell(QPoint(16, 15)), CellState::Wall);

    // Driving works over the new peer.
    window.mapPanel()->view()->setFocus();
    window.teleop().press(DriveCommand::Forward);
    QByteArray sent;
    ASSERT_TRUE(waitUntil([&] {
        sent += newRobot->readAvailable();
        return sent.size() > robotStateRequestFrames().size();
    }));
    window.teleop().releaseAll();
    // Back, the station first asks the robot for its settings and its phase again.
    EXPECT_TRUE(sent.startsWith(robotStateRequestFrames()));
    EXPECT_EQ(static_cast<uint8_t>(sent[robotStateRequestFrames().size()]), RONNY_HDR_DRIVE_FORWARD);
}
