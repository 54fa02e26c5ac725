// The serial link: decoding on its own thread, batches on the GUI thread,
// and closing by the user while it reconnects.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <gtest/gtest.h>

#include "link/serial_link.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/timed_events.hpp"

using namespace ronny::link;
using namespace ronny::test;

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

// "runs/x/tty" names a file under the working directory, as for every other
// program (QSerialPort alone would look for /dev/runs/x/tty).
TEST(SerialLink, ARelativePortPathIsTakenAgainstTheWorkingDirectory)
{
    PtyPair robot;
    QTemporaryDir dir;
    ASSERT_TRUE(QDir().mkpath(dir.filePath(QStringLiteral("runs/x"))));
    const QString linkPath = dir.filePath(QStringLiteral("runs/x/tty"));
    ASSERT_TRUE(QFile::link(robot.slavePath(), linkPath));
    const QString relative = QDir::current().relativeFilePath(linkPath);
    ASSERT_FALSE(QDir::isAbsolutePath(relative)) << relative.toStdString();
    SerialLink link(relative);
    std::vector<ronny::Event> events;
    QObject::connect(&link, &Link::batchDecoded, [&](const DecodedBatch &batch) {
        appendEvents(batch, ronny::recording::Direction::Received, events);
    });
    link.open();
    ASSERT_TRUE(waitUntil([&] { return link.state() == LinkState::Open; })) << link.statusText().toStdString();
    robot.write(positionFrame(7, 8));
    ASSERT_TRUE(waitUntil([&] { return events.size() >= 1; }));
    EXPECT_EQ(ronny::idOf(events[0].message), RONNY_MSG_POSITION);
}
