// Delete on real files under a test home: the recording and its note go to
// the desktop's trash (files/ and info/ of the freedesktop.org trash), Undo
// brings both back; with no trash a confirmation names the file, its date
// and its length before anything is deleted for good; the recording being
// written is never deleted.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "tests/support/session_files.hpp"
#include "tests/support/test_home.hpp"
#include "tests/widgets/session_list_steps.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::test;
using namespace ronny::widgets;

namespace {
QString readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

class SessionDelete : public ::testing::Test {
protected:
    void SetUp() override
    {
        folder = home.folder(QStringLiteral("sessions"));
        const QDir dir(folder);
        kept = dir.filePath(QStringLiteral("2026-04-01_10-00-00.ronnyrec"));
        doomed = dir.filePath(QStringLiteral("2026-04-02_10-00-00.ronnyrec"));
        ASSERT_TRUE(writeSessionFile(kept, "serial", {"port", "/dev/rfcomm0"}, 1000000));
        ASSERT_TRUE(writeSessionFile(doomed, "simulator", {"maze", "09-goal-far.txt"}, 61000000));
        QFile note(doomed + QStringLiteral(".note.txt"));
        ASSERT_TRUE(note.open(QIODevice::WriteOnly));
        note.write("KP 6400: wobbled");
        note.close();
        list.resize(900, 400);
        list.show();
        ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(folder); }));
    }

    // Selects the doomed one (row 0, the newest) and presses Delete.
    void selectAndPressDelete(const QString &path)
    {
        list.selectPaths({path});
        list.activateWindow(); // again, after a question was answered
        ASSERT_TRUE(QTest::qWaitForWindowActive(&list));
        list.table()->setFocus();
        QTest::keyClick(list.table(), Qt::Key_Delete);
    }

    TestHome home;
    QString folder;
    QString kept;
    QString doomed;
    SessionList list;
};
} // namespace

TEST_F(SessionDelete, DeleteMovesTheRecordingAndItsNoteToTheTrashAndUndoBringsThemBack)
{
    selectAndPressDelete(doomed);
    const QString trashed = QDir(home.trash()).filePath(QStringLiteral("files/2026-04-02_10-00-00.ronnyrec"));
    EXPECT_FALSE(QFileInfo::exists(doomed));
    EXPECT_FALSE(QFileInfo::exists(doomed + QStringLiteral(".note.txt")));
    EXPECT_TRUE(QFileInfo::exists(trashed));
    EXPECT_EQ(readAll(trashed + QStringLiteral(".note.txt")), QStringLiteral("KP 6400: wobbled"));
    const QString info = readAll(QDir(home.trash()).filePath(QStringLiteral("info/2026-04-02_10-00-00.ronnyrec.trashinfo")));
    EXPECT_TRUE(info.contains(QStringLiteral("Path="))) << info.toStdString();
    EXPECT_TRUE(QFileInfo::exists(kept));
    EXPECT_TRUE(list.messageLabel()->text().contains(QStringLiteral("Moved 2026-04-02_10-00-00.ronnyrec to the trash")))
        << list.messageLabel()->text().toStdString();
    ASSERT_TRUE(waitUntil([&] { return list.model()->rowCount() == 1; }));
    ASSERT_TRUE(list.undoButton()->isEnabled());

    QSignalSpy refreshed(&list, &SessionList::refreshed);
    QTest::mouseClick(list.undoButton(), Qt::LeftButton);
    EXPECT_TRUE(QFileInfo::exists(doomed));
    EXPECT_EQ(readAll(doomed + QStringLiteral(".note.txt")), QStringLiteral("KP 6400: wobbled"));
    EXPECT_FALSE(QFileInfo::exists(trashed));
    EXPECT_FALSE(QFileInfo::exists(QDir(home.trash()).filePath(QStringLiteral("info/2026-04-02_10-00-00.ronnyrec.trashinfo"))));
    ASSERT_TRUE(waitUntil([&] { return !refreshed.isEmpty(); }));
    EXPECT_EQ(list.model()->rowCount(), 2);
    EXPECT_EQ(list.selectedPaths(), QStringList{doomed}); // back, and picked again
    EXPECT_FALSE(list.undoButton()->isEnabled());
}

TEST_F(SessionDelete, CtrlZUndoesTwoDeletesLastFirst)
{
    selectAndPressDelete(doomed);
    ASSERT_TRUE(waitUntil([&] { return list.model()->rowCount() == 1; }));
    selectAndPressDelete(kept);
    ASSERT_TRUE(waitUntil([&] { return list.model()->rowCount() == 0; }));
    QTest::keyClick(list.table(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_TRUE(QFileInfo::exists(kept));
    EXPECT_FALSE(QFileInfo::exists(doomed));
    QTest::keyClick(list.table(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_TRUE(QFileInfo::exists(doomed));
}

TEST_F(SessionDelete, WithNoTrashAConfirmationNamesTheFileItsDateAndLengthFirst)
{
    home.blockTheTrash();
    selectAndPressDelete(doomed);
    ASSERT_NE(list.pendingConfirmation(), nullptr);
    EXPECT_TRUE(QFileInfo::exists(doomed)) << "nothing goes before the answer";
    const QString question = list.pendingConfirmation()->text();
    EXPECT_TRUE(question.contains(QStringLiteral("2026-04-02_10-00-00.ronnyrec"))) << question.toStdString();
    EXPECT_TRUE(question.contains(list.sessions().front().started)) << question.toStdString();
    EXPECT_TRUE(question.contains(QStringLiteral("1:01.0 long"))) << question.toStdString();
    EXPECT_TRUE(question.contains(QStringLiteral("cannot be undone"))) << question.toStdString();

    QTest::mouseClick(list.pendingConfirmation()->button(QMessageBox::Cancel), Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return list.pendingConfirmation() == nullptr; }));
    EXPECT_TRUE(QFileInfo::exists(doomed));
    EXPECT_EQ(list.messageLabel()->text(), QStringLiteral("Nothing deleted."));

    selectAndPressDelete(doomed);
    ASSERT_NE(list.pendingConfirmation(), nullptr);
    QAbstractButton *forGood = nullptr;
    for (QAbstractButton *button : list.pendingConfirmation()->buttons()) {
        if (button->text() == QStringLiteral("Delete for good")) {
            forGood = button;
        }
    }
    ASSERT_NE(forGood, nullptr);
    QTest::mouseClick(forGood, Qt::LeftButton);
    ASSERT_TRUE(waitUntil([&] { return list.pendingConfirmation() == nullptr; }));
    EXPECT_FALSE(QFileInfo::exists(doomed));
    EXPECT_FALSE(QFileInfo::exists(doomed + QStringLiteral(".note.txt")));
    EXPECT_TRUE(QFileInfo::exists(kept));
    EXPECT_FALSE(list.canUndo());
}

TEST_F(SessionDelete, TheRecordingBeingWrittenIsNeverDeleted)
{
    ASSERT_TRUE(refreshOf(list, [&] { list.setCurrentRecording(doomed); }));
    selectAndPressDelete(doomed);
    EXPECT_TRUE(QFileInfo::exists(doomed));
    EXPECT_TRUE(list.messageLabel()->text().contains(QStringLiteral("being recorded now")));
    // Not with others either: nothing at all goes.
    list.selectPaths({doomed, kept});
    QTest::mouseClick(list.deleteButton(), Qt::LeftButton);
    EXPECT_TRUE(QFileInfo::exists(doomed));
    EXPECT_TRUE(QFileInfo::exists(kept));
    EXPECT_TRUE(list.messageLabel()->text().contains(QStringLiteral("Nothing deleted")));
    EXPECT_FALSE(QFileInfo::exists(QDir(home.trash()).filePath(QStringLiteral("files"))) &&
                 !QDir(QDir(home.trash()).filePath(QStringLiteral("files"))).isEmpty());
}
