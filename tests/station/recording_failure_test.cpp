// Recording that cannot work is told in the window, with the reason and what
// to do, and starts again by itself, into a new file, once it can; the
// session folder keeps to its size limit, the oldest sessions going first,
// and a session above its limit continues in a new file.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "station/main_window.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/pty_pair.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"
#include "tests/support/temporary_settings.hpp"
#include "widgets/recording_notice.hpp"

using namespace ronny::link;
using namespace ronny::station;
using namespace ronny::test;

TEST(RecordingFailure, TheWindowSaysWhyAndRecordingResumesIntoANewFileWhenItCan)
{
    QTemporaryDir scratch;
    // A file where the session folder should be: no folder can be made.
    const QString blocker = scratch.filePath(QStringLiteral("data"));
    QFile file(blocker);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    const QString folder = blocker + QStringLiteral("/sessions");

    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    auto *notice = window.findChild<ronny::widgets::RecordingNotice *>(QStringLiteral("recordingNotice"));
    ASSERT_NE(notice, nullptr);
    EXPECT_TRUE(notice->isHidden());
    window.session().setRecordingDirectory(folder);
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    robot.write(positionFrame(1, 1));
    ASSERT_TRUE(waitUntil([&] { return !notice->isHidden(); }));
    EXPECT_TRUE(notice->text().contains(QStringLiteral("Not recording"))) << notice->text().toStdString();
    EXPECT_TRUE(notice->text().contains(folder)) << notice->text().toStdString();
    EXPECT_TRUE(notice->text().contains(QStringLiteral("by itself"))) << notice->text().toStdString();

    // The folder becomes possible; the traffic goes on.
    ASSERT_TRUE(QFile::remove(blocker));
    ASSERT_TRUE(waitUntil(
        [&] {
            robot.write(positionFrame(2, 2));
            spin(50);
            return !window.session().recordingPath().isEmpty();
        },
        6000));
    EXPECT_TRUE(notice->isHidden());
    EXPECT_EQ(QFileInfo(window.session().recordingPath()).dir().absolutePath(), QDir(folder).absolutePath());
    EXPECT_EQ(sessionFiles(folder).size(), 1);
}

TEST(RecordingLimits, ALongSessionContinuesInANewFileAndTheOldestSessionsGo)
{
    QTemporaryDir sessions;
    // Two old sessions of 40 KB each, older by name than any new one.
    for (const char *name : {"2000-01-01_00-00-00.ronnyrec", "2000-01-02_00-00-00.ronnyrec"}) {
        QFile old(QDir(sessions.path()).filePath(QString::fromLatin1(name)));
        ASSERT_TRUE(old.open(QIODevice::WriteOnly));
        old.write(QByteArray(40 * 1024, 'x'));
        QFile note(old.fileName() + QStringLiteral(".note.txt")); // its side file goes with it
        ASSERT_TRUE(note.open(QIODevice::WriteOnly));
        note.write("an old note");
    }
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window(settings.settings());
    RecordingLimits limits;
    limits.sessionBytes = 16 * 1024;
    limits.folderBytes = 60 * 1024;
    window.session().setRecordingLimits(limits);
    window.session().setRecordingDirectory(sessions.path());
    window.session().openSerial(robot.slavePath(), 115200);
    ASSERT_TRUE(waitUntil([&] { return window.session().link()->state() == LinkState::Open; }));
    QByteArray chunk;
    for (int i = 0; i < 1000; ++i) {
        chunk += positionFrame(i % 30, 3);
    }
    QStringList paths;
    for (int round = 0; round < 12; ++round) { // 36 KB in all
        robot.write(chunk);
        spin(60);
        const QString path = window.session().recordingPath();
        if (!path.isEmpty() && !paths.contains(path)) {
            paths << path;
        }
    }
    ASSERT_TRUE(waitUntil([&] { return paths.size() >= 2; }));
    EXPECT_GE(paths.size(), 2) << "the session continued in a new file";
    const QStringList files = sessionFiles(sessions.path());
    EXPECT_FALSE(files.contains(QDir(sessions.path()).filePath(QStringLiteral("2000-01-01_00-00-00.ronnyrec"))));
    EXPECT_FALSE(QFileInfo::exists(QDir(sessions.path()).filePath(QStringLiteral("2000-01-01_00-00-00.ronnyrec.note.txt"))));
    qint64 total = 0;
    for (const QString &path : files) {
        total += QFileInfo(path).size();
    }
    EXPECT_LE(total, limits.folderBytes + limits.sessionBytes + 8 * 1024) << files.join(QLatin1Char(' ')).toStdString();
}
