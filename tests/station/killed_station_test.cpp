// A kill -9 of the real program loses nothing it had received: the session
// file holds every byte.
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <csignal>
#include <gtest/gtest.h>

#include "recording/reader.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"

using namespace ronny::test;
using ronny::recording::Direction;

TEST(SessionRecording, AKilledStationHasRecordedEveryByteItReceived)
{
    QTemporaryDir sessions;
    ASSERT_TRUE(sessions.isValid());
    PtyPair robot;
    QProcess station;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    environment.insert(QStringLiteral("XDG_CONFIG_HOME"), sessions.filePath(QStringLiteral("config")));
    station.setProcessEnvironment(environment);
    station.start(QStringLiteral(RONNY_STATION_PROGRAM),
                  {QStringLiteral("--port"), robot.slavePath(), QStringLiteral("--session-dir"),
                   sessions.filePath(QStringLiteral("sessions")), QStringLiteral("--screenshot"),
                   sessions.filePath(QStringLiteral("shot.png")), QStringLiteral("--after"), QStringLiteral("120")});
    ASSERT_TRUE(station.waitForStarted(10000));

    // The station opens the port once its window is up; until then the
    // robot's bytes would wait in the terminal, so send once it is reading.
    QByteArray written;
    const QByteArray first = positionFrame(2, 2);
    robot.write(first);
    written += first;
    ASSERT_TRUE(waitUntil([&] { return !sessionFiles(sessions.filePath(QStringLiteral("sessions"))).isEmpty(); }, 15000))
        << station.readAllStandardError().toStdString();
    for (int i = 0; i < 40; ++i) {
        const QByteArray chunk = i % 2 ? wallFrame(i % 17, 3) : odometryFrame(i, 0);
        robot.write(chunk);
        written += chunk;
        spin(10);
    }
    // Time for the last chunk to cross the terminal; then no clean exit.
    spin(300);
    ::kill(static_cast<pid_t>(station.processId()), SIGKILL);
    ASSERT_TRUE(station.waitForFinished(10000));
    EXPECT_EQ(station.exitStatus(), QProcess::CrashExit);

    const QStringList files = sessionFiles(sessions.filePath(QStringLiteral("sessions")));
    ASSERT_EQ(files.size(), 1);
    const auto recording = ronny::recording::readRecordingFile(files.first().toStdString());
    ASSERT_TRUE(recording.readable());
    EXPECT_TRUE(recording.damage.empty());
    EXPECT_EQ(bytesOf(recording, Direction::Received), written);
}
