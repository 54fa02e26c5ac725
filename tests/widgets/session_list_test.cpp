// The session list on real files: each column read from the file's header
// and end (link kind, port or maze, start time, length, size, damage), the
// samples listed after the sessions and never deleted, and the session being
// recorded shown growing without a refresh.
#include <QDateTime>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "recording/writer.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::recording;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {

// A session of `link` with its one setting, a position every 0.5 s up to `lastUs`.
void writeSessionFile(const QString &path, const std::string &link, const std::pair<std::string, std::string> &setting,
                      uint64_t lastUs)
{
    SessionHeader header;
    header.link = link;
    header.linkSettings = {setting};
    header.startUnixUs = 1765000000000000; // 2025-12-06 05:46:40 UTC
    Writer writer(path.toStdString(), header, Writer::Mode::Replace);
    for (uint64_t t = 0; t <= lastUs; t += 500000) {
        const QByteArray frame = positionFrame(1, 1);
        ASSERT_TRUE(writer.appendAt(Direction::Received, t, reinterpret_cast<const uint8_t *>(frame.constData()),
                                    static_cast<std::size_t>(frame.size())));
    }
}

QString cell(const SessionList &list, int row, SessionList::Column column)
{
    const QTableWidgetItem *item = list.table()->item(row, column);
    return item ? item->text() : QString();
}

bool refreshOf(SessionList &list, const std::function<void()> &change)
{
    QSignalSpy refreshed(&list, &SessionList::refreshed);
    change();
    return waitUntil([&] { return !refreshed.isEmpty(); });
}

} // namespace

TEST(SessionListColumns, ShowLinkPortOrMazeStartLengthSizeAndDamageThenTheSamples)
{
    QTemporaryDir sessions;
    QTemporaryDir samples;
    const QString serial = sessions.filePath(QStringLiteral("2026-01-02_10-00-00.ronnyrec"));
    const QString simulated = sessions.filePath(QStringLiteral("2026-01-03_10-00-00.ronnyrec"));
    const QString sample = samples.filePath(QStringLiteral("sample-session.ronnyrec"));
    writeSessionFile(serial, "serial", {"port", "/dev/rfcomm0"}, 2500000);
    writeSessionFile(simulated, "simulator", {"maze", "09-goal-far.txt"}, 61000000);
    writeSessionFile(sample, "simulator", {"maze", "01-straight.txt"}, 1000000);
    QFile cut(serial);
    ASSERT_TRUE(cut.resize(cut.size() - 3)); // the last record cut short

    SessionList list;
    ASSERT_TRUE(refreshOf(list, [&] {
        list.setDirectory(sessions.path());
        list.setSampleDirectory(samples.path());
    }));
    ASSERT_EQ(list.table()->rowCount(), 3);
    const QString started = QDateTime::fromMSecsSinceEpoch(1765000000000).toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    // Newest first, then the sample.
    EXPECT_EQ(cell(list, 0, SessionList::Started), started);
    EXPECT_EQ(cell(list, 0, SessionList::Length), QStringLiteral("1:01.0"));
    EXPECT_EQ(cell(list, 0, SessionList::LinkKind), QStringLiteral("simulator"));
    EXPECT_EQ(cell(list, 0, SessionList::PortOrMaze), QStringLiteral("09-goal-far.txt"));
    EXPECT_EQ(cell(list, 0, SessionList::Damage), QStringLiteral("none"));
    EXPECT_EQ(cell(list, 0, SessionList::File), QStringLiteral("2026-01-03_10-00-00.ronnyrec"));
    EXPECT_EQ(cell(list, 1, SessionList::LinkKind), QStringLiteral("serial"));
    EXPECT_EQ(cell(list, 1, SessionList::PortOrMaze), QStringLiteral("/dev/rfcomm0"));
    EXPECT_EQ(cell(list, 1, SessionList::Length), QStringLiteral("0:02.0")); // the cut record at 2.5 s is lost
    EXPECT_TRUE(cell(list, 1, SessionList::Damage).contains(QStringLiteral("file ends inside a record")))
        << cell(list, 1, SessionList::Damage).toStdString();
    EXPECT_EQ(list.sessions()[1].sizeBytes, QFileInfo(serial).size());
    EXPECT_EQ(cell(list, 2, SessionList::Started), started + QStringLiteral(" (sample)"));
    EXPECT_EQ(cell(list, 2, SessionList::PortOrMaze), QStringLiteral("01-straight.txt"));

    EXPECT_FALSE(list.deleteSession(sample));
    EXPECT_TRUE(QFileInfo::exists(sample));
    EXPECT_TRUE(list.messageLabel()->text().contains(QStringLiteral("sample")));
}

TEST(SessionListLive, TheSessionBeingRecordedShowsItsLengthAndSizeAsTheyGrow)
{
    QTemporaryDir sessions;
    const QString path = sessions.filePath(QStringLiteral("2026-01-02_10-00-00.ronnyrec"));
    SessionHeader header;
    header.link = "serial";
    header.linkSettings = {{"port", "/dev/pts/7"}};
    Writer writer(path.toStdString(), header, Writer::Mode::Replace);
    const QByteArray frame = positionFrame(2, 2);
    const auto append = [&](uint64_t timeUs) {
        return writer.appendAt(Direction::Received, timeUs, reinterpret_cast<const uint8_t *>(frame.constData()),
                               static_cast<std::size_t>(frame.size()));
    };
    ASSERT_TRUE(append(100000));

    SessionList list;
    ASSERT_TRUE(refreshOf(list, [&] {
        list.setDirectory(sessions.path());
        list.setCurrentRecording(path);
    }));
    ASSERT_EQ(list.table()->rowCount(), 1);
    EXPECT_EQ(cell(list, 0, SessionList::Length), QStringLiteral("0:00.1"));

    ASSERT_TRUE(append(4200000));
    QSignalSpy read(&list, &SessionList::currentRecordingRead);
    ASSERT_TRUE(waitUntil([&] { return cell(list, 0, SessionList::Length) == QStringLiteral("0:04.2"); },
                          3 * SessionList::kLiveIntervalMs));
    EXPECT_FALSE(read.isEmpty()); // by the live reading, not a refresh
    EXPECT_EQ(list.sessions()[0].sizeBytes, QFileInfo(path).size());
    EXPECT_TRUE(cell(list, 0, SessionList::Started).contains(QStringLiteral("(recording)")));
}
