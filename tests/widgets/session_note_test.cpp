// A session's note, written in the list as a user does (F2 on the note's
// cell, lines typed, Ctrl+Return), is kept beside the recording, travels
// with it when both files are copied, and any text is kept exactly or
// refused with the reason, the note stored before left intact.
#include <QDir>
#include <QFile>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "tests/support/session_files.hpp"
#include "tests/widgets/session_list_steps.hpp"
#include "widgets/session_list.hpp"
#include "widgets/session_note.hpp"

using namespace ronny::test;
using namespace ronny::widgets;

namespace {
QByteArray fileBytes(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The note editor open now (a closed one is hidden at once, deleted later).
QPlainTextEdit *openEditor(const SessionList &list)
{
    for (QPlainTextEdit *editor : list.table()->findChildren<QPlainTextEdit *>()) {
        if (editor->isVisible()) {
            return editor;
        }
    }
    return nullptr;
}

QPlainTextEdit *openNoteEditor(SessionList &list, int row)
{
    QTableView *table = list.table();
    table->setFocus();
    table->setCurrentIndex(list.model()->index(row, SessionTableModel::Note));
    QTest::keyClick(table, Qt::Key_F2);
    return openEditor(list);
}

class SessionNotes : public ::testing::Test {
protected:
    void SetUp() override
    {
        recording = QDir(sessions.path()).filePath(QStringLiteral("2026-05-01_10-00-00.ronnyrec"));
        ASSERT_TRUE(writeSessionFile(recording, "simulator", {"maze", "09-goal-far.txt"}, 2000000));
        list.resize(900, 400);
        list.show();
        ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(sessions.path()); }));
    }
    QTemporaryDir sessions;
    QString recording;
    SessionList list;
};
} // namespace

TEST_F(SessionNotes, ANoteTypedInTheListIsKeptBesideTheRecordingAndTravelsWithIt)
{
    QPlainTextEdit *editor = openNoteEditor(list, 0);
    ASSERT_NE(editor, nullptr);
    QTest::keyClicks(editor, QStringLiteral("KP 6400, KD 4640"));
    QTest::keyClick(editor, Qt::Key_Return); // a new line, not the end
    QTest::keyClicks(editor, QStringLiteral("drifted left on the long corridor"));
    QTest::keyClick(editor, Qt::Key_Return, Qt::ControlModifier);
    EXPECT_EQ(openEditor(list), nullptr);

    const QString side = recording + QStringLiteral(".note.txt");
    EXPECT_EQ(fileBytes(side), QByteArray("KP 6400, KD 4640\ndrifted left on the long corridor"));
    EXPECT_EQ(list.cellText(0, SessionTableModel::Note), QStringLiteral("KP 6400, KD 4640 \u2026"));
    EXPECT_EQ(list.model()->index(0, SessionTableModel::Note).data(Qt::ToolTipRole).toString(),
              QStringLiteral("KP 6400, KD 4640\ndrifted left on the long corridor"));

    // Copied with its side file to another folder: the note is there too.
    QTemporaryDir elsewhere;
    const QString copy = QDir(elsewhere.path()).filePath(QStringLiteral("2026-05-01_10-00-00.ronnyrec"));
    ASSERT_TRUE(QFile::copy(recording, copy));
    ASSERT_TRUE(QFile::copy(side, copy + QStringLiteral(".note.txt")));
    SessionList other;
    ASSERT_TRUE(refreshOf(other, [&] { other.setDirectory(elsewhere.path()); }));
    ASSERT_EQ(other.model()->rowCount(), 1);
    EXPECT_EQ(other.sessions().front().note, QStringLiteral("KP 6400, KD 4640\ndrifted left on the long corridor"));

    // Escape drops a change; an emptied note removes its file.
    editor = openNoteEditor(list, 0);
    ASSERT_NE(editor, nullptr);
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("not this"));
    QTest::keyClick(editor, Qt::Key_Escape);
    EXPECT_EQ(fileBytes(side), QByteArray("KP 6400, KD 4640\ndrifted left on the long corridor"));
    editor = openNoteEditor(list, 0);
    ASSERT_NE(editor, nullptr);
    editor->selectAll();
    QTest::keyClick(editor, Qt::Key_Delete);
    QTest::keyClick(editor, Qt::Key_Return, Qt::ControlModifier);
    EXPECT_FALSE(QFileInfo::exists(side));
    EXPECT_TRUE(list.cellText(0, SessionTableModel::Note).isEmpty());
}

TEST_F(SessionNotes, AnyTextIsKeptExactlyAndTooLongANoteIsRefusedWithTheReason)
{
    // Newlines of every kind, tabs, a NUL, letters beyond Latin-1 and an emoji.
    const QString odd = QStringLiteral("r\u00e5d: \u00e5ka \u00e4nnu\r\n\ttab\n\n") + QChar(u'\0') +
                        QStringLiteral("end \U0001F916");
    ASSERT_TRUE(list.model()->setData(list.model()->index(0, SessionTableModel::Note), odd));
    EXPECT_EQ(readNote(recording).text, odd);
    EXPECT_EQ(list.sessions().front().note, odd);

    const QString megabyte(1024 * 1024, QChar(u'x'));
    ASSERT_TRUE(list.model()->setData(list.model()->index(0, SessionTableModel::Note), megabyte));
    EXPECT_EQ(readNote(recording).text, odd) << "the note stored before stays";
    EXPECT_EQ(list.sessions().front().note, odd);
    const QString message = list.messageLabel()->text();
    EXPECT_TRUE(message.startsWith(QStringLiteral("Note not kept: The note is 1 MiB; a note holds 64 KiB.")))
        << message.toStdString();

    // A note file grown beyond the limit outside the station is not read,
    // and says so; the list shows the rest as ever.
    QFile big(notePath(recording));
    ASSERT_TRUE(big.open(QIODevice::WriteOnly));
    big.write(QByteArray(kMaxNoteBytes + 1, 'y'));
    big.close();
    ASSERT_TRUE(refreshOf(list, [&] { list.refresh(); }));
    EXPECT_EQ(list.cellText(0, SessionTableModel::Note), QStringLiteral("(note not shown)"));
    EXPECT_TRUE(list.model()->index(0, SessionTableModel::Note).data(Qt::ToolTipRole).toString().contains(
        QStringLiteral("more than a note holds")));
    EXPECT_FALSE(list.model()->flags(list.model()->index(0, SessionTableModel::Note)) & Qt::ItemIsEditable);
    EXPECT_EQ(list.cellText(0, SessionTableModel::Length), QStringLiteral("0:02.0"));
}

TEST_F(SessionNotes, ANoteThatCannotBeWrittenSaysWhyAndKeepsTheOld)
{
    ASSERT_EQ(writeNote(recording, QStringLiteral("first")), QString());
    // The note's file cannot be replaced: a folder stands where it goes.
    ASSERT_TRUE(QFile::remove(notePath(recording)));
    ASSERT_TRUE(QDir().mkdir(notePath(recording)));
    ASSERT_TRUE(list.model()->setData(list.model()->index(0, SessionTableModel::Note), QStringLiteral("second")));
    EXPECT_TRUE(list.messageLabel()->text().startsWith(QStringLiteral("Note not kept: cannot store the note beside")))
        << list.messageLabel()->text().toStdString();
    EXPECT_TRUE(QFileInfo(notePath(recording)).isDir());
}
