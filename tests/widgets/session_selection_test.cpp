// The selection stays on the recording the user picked, not on a row
// number, through every change of the list: a new session at the top,
// another one vanishing, the samples listed late, the current recording
// growing, a refresh.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "tests/support/session_files.hpp"
#include "tests/widgets/session_list_steps.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::test;
using namespace ronny::widgets;

namespace {
int highlightedRow(const SessionList &list)
{
    const QList<QModelIndex> rows = list.table()->selectionModel()->selectedRows();
    return rows.size() == 1 ? rows.front().row() : -1;
}
} // namespace

TEST(SessionListSelection, FollowsTheRecordingWhenRowsComeAndGo)
{
    QTemporaryDir sessions;
    QTemporaryDir samples;
    const QDir dir(sessions.path());
    const QString older = dir.filePath(QStringLiteral("2026-02-01_10-00-00.ronnyrec"));
    const QString picked = dir.filePath(QStringLiteral("2026-02-02_10-00-00.ronnyrec"));
    ASSERT_TRUE(writeSessionFile(older, "serial", {"port", "/dev/rfcomm0"}, 1000000));
    ASSERT_TRUE(writeSessionFile(picked, "serial", {"port", "/dev/rfcomm0"}, 2000000));
    ASSERT_TRUE(writeSessionFile(samples.filePath(QStringLiteral("sample.ronnyrec")), "simulator", {"maze", "a.txt"}, 0));

    SessionList list;
    list.resize(800, 400);
    list.show();
    ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(sessions.path()); }));
    ASSERT_EQ(list.model()->rowCount(), 2);
    clickRow(list, 0);
    ASSERT_EQ(list.selectedPaths(), QStringList{picked});

    // A new session at the top (the link opened again): the rows move down,
    // the selection with them.
    const QString newest = dir.filePath(QStringLiteral("2026-02-03_10-00-00.ronnyrec"));
    ASSERT_TRUE(writeSessionFile(newest, "serial", {"port", "/dev/rfcomm0"}, 500000));
    ASSERT_TRUE(refreshOf(list, [&] { list.setCurrentRecording(newest); }));
    ASSERT_EQ(list.model()->rowCount(), 3);
    EXPECT_EQ(list.selectedPaths(), QStringList{picked});
    EXPECT_EQ(highlightedRow(list), 1);
    EXPECT_EQ(list.table()->currentIndex().data(SessionTableModel::PathRole).toString(), picked);

    // The samples come in late, the older one goes, the current one grows.
    ASSERT_TRUE(refreshOf(list, [&] { list.setSampleDirectory(samples.path()); }));
    ASSERT_TRUE(QFile::remove(older));
    ASSERT_TRUE(writeSessionFile(newest, "serial", {"port", "/dev/rfcomm0"}, 2500000));
    ASSERT_TRUE(refreshOf(list, [&] { list.refresh(); }));
    ASSERT_EQ(list.model()->rowCount(), 3); // newest, picked, the sample
    EXPECT_EQ(list.selectedPaths(), QStringList{picked});
    EXPECT_EQ(highlightedRow(list), 1);

    // The picked one goes (outside the station): nothing is selected, so
    // Delete has nothing to act on.
    ASSERT_TRUE(QFile::remove(picked));
    ASSERT_TRUE(refreshOf(list, [&] { list.refresh(); }));
    EXPECT_TRUE(list.selectedPaths().isEmpty());
    EXPECT_FALSE(list.deleteButton()->isEnabled());
    EXPECT_FALSE(list.replayButton()->isEnabled());
}

TEST(SessionListSelection, TwoOrMoreSelectedSessionsCanBeCompared)
{
    QTemporaryDir sessions;
    const QDir dir(sessions.path());
    QStringList paths;
    for (const char *name : {"2026-03-01_10-00-00.ronnyrec", "2026-03-02_10-00-00.ronnyrec", "2026-03-03_10-00-00.ronnyrec"}) {
        paths << dir.filePath(QString::fromLatin1(name));
        ASSERT_TRUE(writeSessionFile(paths.back(), "simulator", {"maze", "09-goal-far.txt"}, 1000000));
    }
    SessionList list;
    list.resize(800, 400);
    list.show();
    ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(sessions.path()); }));
    QSignalSpy compare(&list, &SessionList::compareRequested);
    clickRow(list, 0);
    EXPECT_FALSE(list.compareButton()->isEnabled());
    QTableView *table = list.table();
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::ControlModifier,
                      table->visualRect(list.model()->index(2, SessionTableModel::Started)).center());
    ASSERT_TRUE(list.compareButton()->isEnabled());
    EXPECT_FALSE(list.replayButton()->isEnabled()); // one at a time
    QTest::mouseClick(list.compareButton(), Qt::LeftButton);
    ASSERT_EQ(compare.size(), 1);
    EXPECT_EQ(compare.front().front().toStringList(), (QStringList{paths[2], paths[0]}));
}
