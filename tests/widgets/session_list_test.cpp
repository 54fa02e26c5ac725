// The session list on real files: each column read from the file's header
// and end (start time, length, size, link, damage), the samples listed
// after the sessions and never deleted, the session being recorded shown
// growing without a refresh, and damaged or foreign files listed as what
// they are without breaking the list.
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "recording/writer.hpp"
#include "tests/support/event_loop.hpp"
#include "tests/support/robot_frames.hpp"
#include "tests/support/session_files.hpp"
#include "tests/widgets/session_list_steps.hpp"
#include "widgets/session_list.hpp"

using namespace ronny::recording;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {

QString cell(const SessionList &list, int row, SessionTableModel::Column column) { return list.cellText(row, column); }

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

} // namespace

TEST(SessionListColumns, ShowStartLengthSizeLinkAndDamageThenTheSamples)
{
    QTemporaryDir sessions;
    QTemporaryDir samples;
    const QString serial = sessions.filePath(QStringLiteral("2026-01-02_10-00-00.ronnyrec"));
    const QString simulated = sessions.filePath(QStringLiteral("2026-01-03_10-00-00.ronnyrec"));
    const QString sample = samples.filePath(QStringLiteral("sample-session.ronnyrec"));
    ASSERT_TRUE(writeSessionFile(serial, "serial", {"port", "/dev/rfcomm0"}, 2500000));
    ASSERT_TRUE(writeSessionFile(simulated, "simulator", {"maze", "09-goal-far.txt"}, 61000000));
    ASSERT_TRUE(writeSessionFile(sample, "simulator", {"maze", "01-straight.txt"}, 1000000));
    QFile cut(serial);
    ASSERT_TRUE(cut.resize(cut.size() - 3)); // the last record cut short

    SessionList list;
    ASSERT_TRUE(refreshOf(list, [&] {
        list.setDirectory(sessions.path());
        list.setSampleDirectory(samples.path());
    }));
    ASSERT_EQ(list.model()->rowCount(), 3);
    const QString started = QDateTime::fromMSecsSinceEpoch(1765000000000).toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    // Newest first, then the sample.
    EXPECT_EQ(cell(list, 0, SessionTableModel::Started), started);
    EXPECT_EQ(cell(list, 0, SessionTableModel::Length), QStringLiteral("1:01.0"));
    EXPECT_EQ(cell(list, 0, SessionTableModel::Link), QStringLiteral("simulator: 09-goal-far.txt"));
    EXPECT_EQ(cell(list, 0, SessionTableModel::Damage), QStringLiteral("none"));
    EXPECT_EQ(cell(list, 0, SessionTableModel::File), QStringLiteral("2026-01-03_10-00-00.ronnyrec"));
    EXPECT_EQ(cell(list, 1, SessionTableModel::Link), QStringLiteral("serial: /dev/rfcomm0"));
    EXPECT_EQ(cell(list, 1, SessionTableModel::Length), QStringLiteral("0:02.0")); // the cut record at 2.5 s is lost
    EXPECT_TRUE(cell(list, 1, SessionTableModel::Damage).contains(QStringLiteral("file ends inside a record")))
        << cell(list, 1, SessionTableModel::Damage).toStdString();
    EXPECT_EQ(list.sessions()[1].sizeBytes, QFileInfo(serial).size());
    EXPECT_EQ(cell(list, 2, SessionTableModel::Started), started + QStringLiteral(" (sample)"));
    EXPECT_EQ(cell(list, 2, SessionTableModel::Link), QStringLiteral("simulator: 01-straight.txt"));
    // Every cell's tooltip holds its whole text, however narrow the column.
    const QModelIndex damage = list.model()->index(1, SessionTableModel::Damage);
    EXPECT_EQ(damage.data(Qt::ToolTipRole).toString(), cell(list, 1, SessionTableModel::Damage));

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
    ASSERT_EQ(list.model()->rowCount(), 1);
    EXPECT_EQ(cell(list, 0, SessionTableModel::Length), QStringLiteral("0:00.1"));

    ASSERT_TRUE(append(4200000));
    QSignalSpy read(&list, &SessionList::currentRecordingRead);
    ASSERT_TRUE(waitUntil([&] { return cell(list, 0, SessionTableModel::Length) == QStringLiteral("0:04.2"); },
                          3 * SessionList::kLiveIntervalMs));
    EXPECT_FALSE(read.isEmpty()); // by the live reading, not a refresh
    EXPECT_EQ(list.sessions()[0].sizeBytes, QFileInfo(path).size());
    EXPECT_TRUE(cell(list, 0, SessionTableModel::Started).contains(QStringLiteral("(recording)")));
    EXPECT_EQ(cell(list, 0, SessionTableModel::Result), QStringLiteral("(recording)"));
}

TEST(SessionListBadFiles, DamagedAndForeignFilesAreListedAsWhatTheyAreAndTheRestStillShows)
{
    QTemporaryDir sessions;
    const QDir dir(sessions.path());
    const QString good = dir.filePath(QStringLiteral("2026-01-05_10-00-00.ronnyrec"));
    ASSERT_TRUE(writeSessionFile(good, "serial", {"port", "/dev/rfcomm0"}, 3000000));
    writeBytes(dir.filePath(QStringLiteral("2026-01-04_10-00-00.ronnyrec")), QByteArray()); // empty
    writeBytes(dir.filePath(QStringLiteral("2026-01-03_10-00-00.ronnyrec")), QByteArray("# a maze, renamed\n+--+\n"));
    QFile header(good);
    ASSERT_TRUE(header.open(QIODevice::ReadOnly));
    writeBytes(dir.filePath(QStringLiteral("2026-01-02_10-00-00.ronnyrec")), header.read(20)); // cut in its header
    writeBytes(dir.filePath(QStringLiteral("track-photo.jpg")), QByteArray(5000, '\xff'));
    ASSERT_TRUE(dir.mkdir(QStringLiteral("2026-01-01_10-00-00.ronnyrec"))); // a folder: not a file
    writeBytes(good + QStringLiteral(".note.txt"), QByteArray("its note"));

    SessionList list;
    ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(sessions.path()); }));
    // The four recordings by name, then the photo; the note is the good
    // one's, not a file of its own; the folder is no file.
    ASSERT_EQ(list.model()->rowCount(), 5);
    EXPECT_EQ(cell(list, 0, SessionTableModel::File), QStringLiteral("2026-01-05_10-00-00.ronnyrec"));
    EXPECT_EQ(cell(list, 0, SessionTableModel::Damage), QStringLiteral("none"));
    EXPECT_EQ(cell(list, 0, SessionTableModel::Note), QStringLiteral("its note"));
    for (int row = 1; row <= 4; ++row) {
        EXPECT_EQ(cell(list, row, SessionTableModel::Started), QStringLiteral("(not a recording)"))
            << row << ": " << cell(list, row, SessionTableModel::Started).toStdString();
        EXPECT_FALSE(cell(list, row, SessionTableModel::Damage).isEmpty()) << row;
        EXPECT_TRUE(cell(list, row, SessionTableModel::Length).isEmpty()) << row;
    }
    EXPECT_TRUE(cell(list, 1, SessionTableModel::Damage).endsWith(QStringLiteral("file is empty")));
    EXPECT_TRUE(cell(list, 2, SessionTableModel::Damage).contains(QStringLiteral("not a Ronny recording")));
    EXPECT_TRUE(cell(list, 3, SessionTableModel::Damage).endsWith(QStringLiteral("file ends inside the header")));
    EXPECT_EQ(cell(list, 4, SessionTableModel::File), QStringLiteral("track-photo.jpg"));
    EXPECT_TRUE(cell(list, 4, SessionTableModel::Damage).contains(QStringLiteral("not a Ronny recording")));
    EXPECT_EQ(cell(list, 4, SessionTableModel::Size), QLocale().formattedDataSize(5000));
}

namespace {
// A session with what the robot sends: its mode, its regulator settings
// and, for an autonomous run, a straight driven 20 mm left of the line.
void writeRun(const QString &path, bool autonomous)
{
    SessionHeader header;
    header.link = "serial";
    Writer writer(path.toStdString(), header, Writer::Mode::Replace);
    uint64_t t = 0;
    const auto send = [&](const QByteArray &frame) {
        t += 100000;
        ASSERT_TRUE(writer.appendAt(Direction::Received, t, reinterpret_cast<const uint8_t *>(frame.constData()),
                                    static_cast<std::size_t>(frame.size())));
    };
    send(autonomous ? autonomousFrame() : manualFrame());
    send(packedFrame([](uint8_t *b, size_t c) { return ronny_pack_regulator_settings(b, c, 100, 145, 4); }));
    for (int i = 0; i < 8; ++i) {
        send(odometryFrame(100, 0));
        const uint16_t mm[RONNY_IR_COUNT] = {150, 150, 130, 130, 600};
        send(relayFrame(mm));
    }
    send(odometryFrame(0, 90));
}
} // namespace

TEST(SessionListResult, SaysManualOrTheMissionsEndTheSettingsInForceAndTheWallFollowingError)
{
    QTemporaryDir sessions;
    const QDir dir(sessions.path());
    writeRun(dir.filePath(QStringLiteral("2026-07-02_10-00-00.ronnyrec")), true);
    writeRun(dir.filePath(QStringLiteral("2026-07-01_10-00-00.ronnyrec")), false);
    writeBytes(dir.filePath(QStringLiteral("2026-06-30_10-00-00.ronnyrec")), QByteArray("no recording"));
    SessionList list;
    ASSERT_TRUE(refreshOf(list, [&] { list.setDirectory(sessions.path()); }));
    ASSERT_TRUE(waitUntil([&] { return !cell(list, 1, SessionTableModel::Result).isEmpty(); }));
    ASSERT_TRUE(waitUntil([&] { return !cell(list, 0, SessionTableModel::Result).isEmpty(); }));
    // The straight: e = 150 - 130 = 20 mm at each of its readings. The run
    // started (autonomous, then driving) and the recording ends in it.
    EXPECT_EQ(cell(list, 0, SessionTableModel::Result), QStringLiteral("incomplete, KP 3200, KD 4640, trim 4, RMS 20.0 mm"));
    const QString why = list.model()->index(0, SessionTableModel::Result).data(Qt::ToolTipRole).toString();
    EXPECT_TRUE(why.contains(QStringLiteral("Wall following: RMS 20.0 mm, peak 20 mm, 0.00 crossings/m over 0.8 m (1 straight)")))
        << why.toStdString();
    EXPECT_EQ(cell(list, 1, SessionTableModel::Result), QStringLiteral("manual, KP 3200, KD 4640, trim 4"));
    spin(100);
    EXPECT_TRUE(cell(list, 2, SessionTableModel::Result).isEmpty()); // no recording: its damage says why
}
