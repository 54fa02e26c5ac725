// Always-on session recording: what the station writes while a link is open,
// and that a kill -9 of the real program loses nothing it had received.
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <csignal>
#include <gtest/gtest.h>

#include "pty_pair.hpp"
#include "recording/reader.hpp"
#include "station/main_window.hpp"
#include "station_test_support.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::station;
using namespace ronny::link;
using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::station::test;
using ronny::recording::Direction;

namespace {

QByteArray bytesOf(const ronny::recording::Recording &recording, Direction direction)
{
    QByteArray all;
    for (const auto &record : recording.records) {
        if (record.direction == direction) {
            all.append(reinterpret_cast<const char *>(record.bytes.data()), static_cast<qsizetype>(record.bytes.size()));
        }
    }
    return all;
}

QStringList sessionFiles(const QString &directory)
{
    QDir dir(directory);
    QStringList paths;
    for (const QString &name : dir.entryList({QStringLiteral("*.ronnyrec")}, QDir::Files, QDir::Name)) {
        paths << dir.filePath(name);
    }
    return paths;
}

} // namespace

TEST(SessionRecording, RecordsEveryByteBothWaysWithTheLinkInTheHeader)
{
    QTemporaryDir sessions;
    ASSERT_TRUE(sessions.isValid());
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    window.session().setRecordingDirectory(sessions.path());
    window.session().openSerial(robot.slavePath(), 57600);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));

    const QByteArray received = positionFrame(3, 4) + wallFrame(5, 6) + odometryFrame(120, 0);
    robot.write(received.left(3));
    spin(30);
    robot.write(received.mid(3));
    ASSERT_TRUE(waitUntil([&] { return !window.session().recordingPath().isEmpty(); }));
    const QByteArray sent = squareFrame(7, 8);
    window.session().link()->write(sent);
    ASSERT_TRUE(waitUntil([&] { return robot.readAvailable().size() > 0; }));

    const QString path = window.session().recordingPath();
    EXPECT_EQ(QFileInfo(path).dir().absolutePath(), QDir(sessions.path()).absolutePath());
    EXPECT_TRUE(QFileInfo(path).fileName().startsWith(QDate::currentDate().toString(Qt::ISODate)));
    ASSERT_TRUE(waitUntil([&] {
        const auto recording = ronny::recording::readRecordingFile(path.toStdString());
        return bytesOf(recording, Direction::Received) == received && bytesOf(recording, Direction::Sent) == sent;
    }));
    const auto recording = ronny::recording::readRecordingFile(path.toStdString());
    ASSERT_TRUE(recording.readable());
    EXPECT_TRUE(recording.damage.empty());
    EXPECT_EQ(recording.header->link, "serial");
    EXPECT_EQ(recording.header->setting("port"), robot.slavePath().toStdString());
    EXPECT_EQ(recording.header->setting("baud"), std::string("57600"));
    EXPECT_EQ(recording.header->appVersion, RONNY_STATION_TEST_VERSION);
    for (std::size_t i = 1; i < recording.records.size(); ++i) {
        EXPECT_GE(recording.records[i].timeUs, recording.records[i - 1].timeUs);
    }
}

TEST(SessionRecording, WithoutADirectoryNothingIsRecorded)
{
    QTemporaryDir sessions;
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    robot.write(positionFrame(1, 1));
    spin(200);
    EXPECT_TRUE(window.session().recordingPath().isEmpty());
    EXPECT_TRUE(sessionFiles(sessions.path()).isEmpty());
}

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

TEST(SessionList, ListsSessionsWithDurationAndSizeAndDeletesAllButTheCurrentOne)
{
    QTemporaryDir sessions;
    ASSERT_TRUE(sessions.isValid());
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    window.session().setRecordingDirectory(sessions.path());
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    robot.write(positionFrame(1, 1));
    ASSERT_TRUE(waitUntil([&] { return !window.session().recordingPath().isEmpty(); }));
    const QString first = window.session().recordingPath();
    spin(300);
    robot.write(positionFrame(1, 2));
    spin(100);

    SessionList *list = window.sessionList();
    list->refresh();
    ASSERT_EQ(list->sessions().size(), 1);
    EXPECT_EQ(QFileInfo(list->sessions().front().path), QFileInfo(first));
    EXPECT_GT(list->sessions().front().durationSeconds, 0.2);
    EXPECT_EQ(list->sessions().front().sizeBytes, QFileInfo(first).size());
    EXPECT_TRUE(list->table()->item(0, 0)->text().contains(QStringLiteral("(recording)")));
    EXPECT_FALSE(list->deleteSession(first));
    EXPECT_TRUE(QFileInfo::exists(first));

    window.session().close();
    EXPECT_FALSE(list->table()->item(0, 0)->text().contains(QStringLiteral("(recording)")));
    EXPECT_TRUE(list->deleteSession(first));
    EXPECT_FALSE(QFileInfo::exists(first));
    EXPECT_TRUE(list->sessions().isEmpty());
}
