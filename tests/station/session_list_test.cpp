// The window's list of recorded sessions follows the recording: the current
// file is listed and cannot be deleted until its link is closed.
#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "station/bundled_maze.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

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
    QSignalSpy refreshed(list, &SessionList::refreshed);
    list->refresh(); // read on a thread of its own
    ASSERT_TRUE(waitUntil([&] { return !refreshed.isEmpty(); }));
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
    spin(200); // the folder read again: still nothing
    EXPECT_TRUE(list->sessions().isEmpty());
}

TEST(SessionList, ListsTheSampleRecordingBundledBesideTheProgram)
{
    SessionList list;
    QSignalSpy refreshed(&list, &SessionList::refreshed);
    list.setSampleDirectory(bundledRecordingFolder(QStringLiteral(RONNY_STATION_PROGRAM_DIR)));
    ASSERT_TRUE(waitUntil([&] { return !refreshed.isEmpty(); }));
    const auto sample = std::find_if(list.sessions().begin(), list.sessions().end(), [](const SessionInfo &info) {
        return QFileInfo(info.path).fileName() == QStringLiteral("sample-session.ronnyrec");
    });
    ASSERT_NE(sample, list.sessions().end());
    EXPECT_TRUE(sample->sample);
    EXPECT_TRUE(sample->problem.isEmpty()) << sample->problem.toStdString();
    EXPECT_GT(sample->durationSeconds, 10.0);
    const int row = static_cast<int>(sample - list.sessions().begin());
    EXPECT_TRUE(list.table()->item(row, SessionList::Started)->text().endsWith(QStringLiteral("(sample)")));
    EXPECT_EQ(list.table()->item(row, SessionList::LinkKind)->text(), QString::fromStdString(sample->header->link));
}
