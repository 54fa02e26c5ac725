// Always-on session recording: what the session writes while a link is open.
#include <QDate>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "recording/reader.hpp"
#include "session/command_frames.hpp"
#include "session/session.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"

using namespace ronny::link;
using namespace ronny::session;
using namespace ronny::test;
using ronny::recording::Direction;

TEST(SessionRecording, RecordsEveryByteBothWaysWithTheLinkInTheHeader)
{
    QTemporaryDir sessions;
    ASSERT_TRUE(sessions.isValid());
    PtyPair robot;
    Session session;
    session.setRecordingDirectory(sessions.path());
    session.openSerial(robot.slavePath(), 57600);
    ASSERT_TRUE(waitUntil([&] { return session.link()->state() == LinkState::Open; }));

    const QByteArray received = positionFrame(3, 4) + wallFrame(5, 6) + odometryFrame(120, 0);
    robot.write(received.left(3));
    spin(30);
    robot.write(received.mid(3));
    ASSERT_TRUE(waitUntil([&] { return !session.recordingPath().isEmpty(); }));
    const QByteArray sent = squareFrame(7, 8);
    session.link()->write(sent);
    ASSERT_TRUE(waitUntil([&] { return robot.readAvailable().size() > 0; }));

    const QString path = session.recordingPath();
    EXPECT_EQ(QFileInfo(path).dir().absolutePath(), QDir(sessions.path()).absolutePath());
    EXPECT_TRUE(QFileInfo(path).fileName().startsWith(QDate::currentDate().toString(Qt::ISODate)));
    ASSERT_TRUE(waitUntil([&] {
        const auto recording = ronny::recording::readRecordingFile(path.toStdString());
        return bytesOf(recording, Direction::Received) == received &&
               bytesOf(recording, Direction::Sent) == robotStateRequestFrames() + sent;
    }));
    const auto recording = ronny::recording::readRecordingFile(path.toStdString());
    ASSERT_TRUE(recording.readable());
    EXPECT_TRUE(recording.damage.empty());
    EXPECT_EQ(recording.header->link, "serial");
    EXPECT_EQ(recording.header->setting("port"), robot.slavePath().toStdString());
    EXPECT_EQ(recording.header->setting("baud"), std::string("57600"));
    EXPECT_EQ(recording.header->appVersion, RONNY_TEST_VERSION);
    for (std::size_t i = 1; i < recording.records.size(); ++i) {
        EXPECT_GE(recording.records[i].timeUs, recording.records[i - 1].timeUs);
    }
}

TEST(SessionRecording, WithoutADirectoryNothingIsRecorded)
{
    QTemporaryDir sessions;
    PtyPair robot;
    Session session;
    session.openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return session.link()->state() == LinkState::Open; }));
    robot.write(positionFrame(1, 1));
    spin(200);
    EXPECT_TRUE(session.recordingPath().isEmpty());
    EXPECT_TRUE(sessionFiles(sessions.path()).isEmpty());
}

TEST(SessionRecording, ChunksAreMergedAndOnDiskWithinTwentyMillisecondsOfQuiet)
{
    QTemporaryDir sessions;
    PtyPair robot;
    Session session;
    session.setRecordingDirectory(sessions.path());
    session.openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return session.link()->state() == LinkState::Open; }));
    // Byte by byte, faster than 20 ms apart: a few records, not one per byte.
    QByteArray received;
    for (int i = 0; i < 30; ++i) {
        received += positionFrame(i, 1);
    }
    for (char byte : received) {
        robot.write(QByteArray(1, byte));
    }
    ASSERT_TRUE(waitUntil([&] { return !session.recordingPath().isEmpty(); }));
    const std::string path = session.recordingPath().toStdString();
    // No more traffic: the timer writes what is pending.
    ASSERT_TRUE(waitUntil([&] { return bytesOf(ronny::recording::readRecordingFile(path), Direction::Received) == received; }, 2000));
    const auto recording = ronny::recording::readRecordingFile(path);
    EXPECT_LT(recording.records.size(), 10u) << "one record per chunk";
    EXPECT_TRUE(recording.damage.empty());
}
