// The window's list of recorded sessions on a real session folder under a
// test home: the current file is listed and cannot be deleted; the reported
// sequence (select a recording, Close and Open the link so a new row comes
// at the top, press Delete) deletes the recording that was selected, to the
// trash, and Undo brings it back.
#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "station/bundled_maze.hpp"
#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"
#include "tests/support/temporary_settings.hpp"
#include "tests/support/test_home.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {
// Opens the robot's port as a user does: its path typed, Open clicked.
void clickOpen(MainWindow &window, const PtyPair &robot)
{
    window.connectionBar()->setPortText(robot.slavePath());
    QTest::mouseClick(window.connectionBar()->openButton(), Qt::LeftButton);
}

void clickRowOf(SessionList &list, const QString &path)
{
    const QModelIndex index = list.model()->index(list.model()->rowOf(path), SessionTableModel::Started);
    list.table()->scrollTo(index);
    QTest::mouseClick(list.table()->viewport(), Qt::LeftButton, Qt::NoModifier, list.table()->visualRect(index).center());
}

QString recordingOnceItStarts(MainWindow &window, PtyPair &robot, const QString &previous)
{
    robot.write(positionFrame(1, 1));
    EXPECT_TRUE(waitUntil([&] {
        return !window.session().recordingPath().isEmpty() && window.session().recordingPath() != previous;
    }));
    return window.session().recordingPath();
}
} // namespace

TEST(SessionList, TheReportedSequenceDeletesTheSelectedRecordingToTheTrashAndUndoBringsItBack)
{
    TestHome home;
    const QString folder = home.folder(QStringLiteral("sessions"));
    // Two sessions of earlier days in the folder.
    const QString monday = QDir(folder).filePath(QStringLiteral("2026-12-21_18-00-00.ronnyrec"));
    const QString tuesday = QDir(folder).filePath(QStringLiteral("2026-12-22_18-00-00.ronnyrec"));
    ASSERT_TRUE(writeSessionFile(monday, "serial", {"port", "/dev/rfcomm0"}, 30000000));
    ASSERT_TRUE(writeSessionFile(tuesday, "serial", {"port", "/dev/rfcomm0"}, 45000000));
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    window.resize(1280, 720);
    window.show();
    window.session().setRecordingDirectory(folder);
    window.dock(QStringLiteral("sessions"))->raise();
    SessionList *list = window.sessionList();

    clickOpen(window, robot);
    ASSERT_TRUE(waitUntil([&] { return window.session().link() && window.session().link()->state() == LinkState::Open; }));
    const QString first = recordingOnceItStarts(window, robot, {});
    ASSERT_TRUE(waitUntil([&] { return list->model()->rowOf(first) == 0; }));

    // The user picks Tuesday's session (the second row of three).
    clickRowOf(*list, tuesday);
    ASSERT_EQ(list->selectedPaths(), QStringList{tuesday});
    ASSERT_EQ(list->model()->rowOf(tuesday), 1);

    // Close and Open: a new recording comes at the top.
    QTest::mouseClick(window.connectionBar()->closeButton(), Qt::LeftButton);
    spin(1100); // a new second: the new file gets a name of its own
    clickOpen(window, robot);
    ASSERT_TRUE(waitUntil([&] { return window.session().link() && window.session().link()->state() == LinkState::Open; }));
    const QString second = recordingOnceItStarts(window, robot, first);
    ASSERT_TRUE(waitUntil([&] { return list->model()->rowOf(second) == 0; }));
    EXPECT_EQ(list->model()->rowOf(tuesday), 2);

    // The highlight stayed on Tuesday's session; Delete takes it, no other.
    EXPECT_EQ(list->selectedPaths(), QStringList{tuesday});
    list->table()->setFocus();
    QTest::keyClick(list->table(), Qt::Key_Delete);
    EXPECT_FALSE(QFileInfo::exists(tuesday));
    EXPECT_TRUE(QFileInfo::exists(QDir(home.trash()).filePath(QStringLiteral("files/2026-12-22_18-00-00.ronnyrec"))));
    for (const QString &kept : {monday, first, second}) {
        EXPECT_TRUE(QFileInfo::exists(kept)) << kept.toStdString();
    }
    EXPECT_TRUE(list->messageLabel()->text().startsWith(QStringLiteral("Moved 2026-12-22_18-00-00.ronnyrec to the trash")))
        << list->messageLabel()->text().toStdString();

    QTest::mouseClick(list->undoButton(), Qt::LeftButton);
    EXPECT_TRUE(QFileInfo::exists(tuesday));
    ASSERT_TRUE(waitUntil([&] { return list->model()->rowOf(tuesday) >= 0 && list->selectedPaths() == QStringList{tuesday}; }));

    // The recording being written is refused, selected alone or with others.
    clickRowOf(*list, second);
    QTest::keyClick(list->table(), Qt::Key_Delete);
    EXPECT_TRUE(QFileInfo::exists(second));
    EXPECT_TRUE(list->messageLabel()->text().contains(QStringLiteral("being recorded now")));
    window.session().close();
}

TEST(SessionList, ListsSessionsWithDurationAndSizeAndDeletesAllButTheCurrentOne)
{
    TestHome home;
    const QString folder = home.folder(QStringLiteral("sessions"));
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    window.session().setRecordingDirectory(folder);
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
    EXPECT_TRUE(list->cellText(0, SessionTableModel::Started).contains(QStringLiteral("(recording)")));
    EXPECT_FALSE(list->deleteSession(first));
    EXPECT_TRUE(QFileInfo::exists(first));

    window.session().close();
    EXPECT_FALSE(list->cellText(0, SessionTableModel::Started).contains(QStringLiteral("(recording)")));
    EXPECT_TRUE(list->deleteSession(first));
    EXPECT_FALSE(QFileInfo::exists(first));
    ASSERT_TRUE(waitUntil([&] { return list->sessions().isEmpty(); }));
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
    EXPECT_TRUE(list.cellText(row, SessionTableModel::Started).endsWith(QStringLiteral("(sample)")));
    EXPECT_TRUE(list.cellText(row, SessionTableModel::Link).startsWith(QString::fromStdString(sample->header->link)));
}
