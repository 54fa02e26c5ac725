// The serial link: decoding on its own thread, batches on the GUI thread, and
// what happens when the port's other end goes away and comes back.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>

#include "link/serial_link.hpp"
#include "station_fixture.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::station::test;

TEST(SerialLink, DecodesOnItsThreadAndDeliversOnTheGuiThread)
{
    PtyPair robot;
    SerialLink link(robot.slavePath());
    std::vector<ronny::Event> events;
    bool allOnGuiThread = true;
    QObject::connect(&link, &Link::batchDecoded, [&](const DecodedBatch &batch) {
        allOnGuiThread = allOnGuiThread && QThread::currentThread() == qApp->thread();
        appendEvents(batch, ronny::recording::Direction::Received, events);
    });
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Open; })) << link.statusText().toStdString();
    EXPECT_NE(link.worker()->thread(), qApp->thread());

    // A frame split over two writes still decodes once.
    const QByteArray bytes = positionFrame(3, 4) + wallFrame(5, 6);
    robot.write(bytes.left(2));
    spin(30);
    robot.write(bytes.mid(2));
    ASSERT_TRUE(waitUntil([&] { return events.size() >= 2; }));
    EXPECT_TRUE(allOnGuiThread);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(ronny::idOf(events[0].message), RONNY_MSG_POSITION);
    EXPECT_EQ(ronny::idOf(events[1].message), RONNY_MSG_MAPPED_WALL);
    EXPECT_EQ(events[1].offset, 3u);
}

TEST(SerialLink, MissingPortFailsWithTheReasonInWords)
{
    QTemporaryDir dir;
    SerialLink link(dir.filePath(QStringLiteral("no-such-port")));
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Failed; }));
    EXPECT_TRUE(link.statusText().contains(QStringLiteral("Could not open"))) << link.statusText().toStdString();
}

TEST(SerialLink, WritesReachThePort)
{
    PtyPair robot;
    SerialLink link(robot.slavePath());
    QSignalSpy written(&link, &Link::bytesWritten);
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Open; }));
    link.write(QByteArray::fromHex("c1c2"));
    QByteArray got;
    ASSERT_TRUE(waitUntil([&] {
        got += robot.readAvailable();
        return got.size() >= 2;
    }));
    EXPECT_EQ(got, QByteArray::fromHex("c1c2"));
    ASSERT_TRUE(waitUntil([&] { return !written.isEmpty(); }));
}

// The robot's port under a stable name (like /dev/rfcomm0), pointing at
// whichever pseudo-terminal currently plays the robot.
class StablePortName {
public:
    QString path() const { return dir_.filePath(QStringLiteral("robot")); }
    void pointAt(const QString &target)
    {
        QFile::remove(path());
        ASSERT_TRUE(QFile::link(target, path()));
    }
    void remove() { QFile::remove(path()); }

private:
    QTemporaryDir dir_;
};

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
        return !sent.isEmpty();
    }));
    window.teleop().releaseAll();
    EXPECT_EQ(static_cast<uint8_t>(sent[0]), RONNY_HDR_DRIVE_FORWARD);
}

TEST(LinkLoss, ClosingByTheUserStopsReconnecting)
{
    PtyPair robot;
    SerialLink link(robot.slavePath());
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Open; }));
    robot.close();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Lost; }, 3000));
    link.close();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Closed; }));
    spin(700);
    EXPECT_EQ(link.state(), LinkState::Closed);
}
