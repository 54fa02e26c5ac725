// Recording on a full disk: the file being written keeps every whole record
// written before the disk filled, the retries leave no empty or headless
// file, the window says it once (the path once, the system's reason, nothing
// more), and when space returns recording resumes into the session's next
// numbered file. Once on a real 2 MB tmpfs (when this process may mount one:
// root, in a mount namespace of its own, so nothing outlives the test), and
// once anywhere, with the full disk made by the file size limit
// (RLIMIT_FSIZE), which fails writes the same way at the same place.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <csignal>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include "recording/reader.hpp"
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

namespace {

// 12 KB of the robot's traffic (written every 20 ms: a disk fills in seconds).
QByteArray trafficPiece(int round)
{
    QByteArray piece;
    for (int i = 0; i < 2000; ++i) {
        piece += positionFrame((round + i) % 33, i % 33) + wallFrame(i % 33, (round + i) % 33);
    }
    return piece;
}

// The window recording a pty's traffic into a folder, counting the notices.
struct RecordingStation {
    TemporarySettings settings;
    PtyPair robot;
    MainWindow window{settings.settings()};
    ronny::widgets::RecordingNotice *notice = nullptr;
    QStringList failures;
    QStringList started;
    int round = 0;

    explicit RecordingStation(const QString &folder)
    {
        notice = window.findChild<ronny::widgets::RecordingNotice *>(QStringLiteral("recordingNotice"));
        QObject::connect(&window.session(), &ronny::session::Session::recordingFailed, &window,
                         [this](const QString &reason) { failures << reason; });
        QObject::connect(&window.session(), &ronny::session::Session::recordingStarted, &window,
                         [this](const QString &path) { started << path; });
        window.session().setRecordingDirectory(folder);
        window.session().openSerial(robot.slavePath(), 115200);
    }
    bool open()
    {
        return waitUntil([&] { return window.session().link()->state() == LinkState::Open; });
    }
    // Sends traffic for `ms`, or until `done` holds.
    bool feedUntil(const std::function<bool()> &done, int ms)
    {
        return waitUntil(
            [&] {
                robot.write(trafficPiece(round++));
                spin(20);
                return done();
            },
            ms);
    }
    void feedFor(int ms)
    {
        feedUntil([] { return false; }, ms);
    }
};

// Every session file of the folder is a readable recording with no damage
// and at least one record: no empty, headless or cut file.
void expectEveryFileIntact(const QString &folder)
{
    for (const QString &path : sessionFiles(folder)) {
        SCOPED_TRACE(path.toStdString());
        const auto recording = ronny::recording::readRecordingFile(path.toStdString());
        EXPECT_TRUE(recording.readable());
        EXPECT_TRUE(recording.damage.empty()) << ronny::recording::describe(recording.damage.front());
        EXPECT_FALSE(recording.records.empty());
    }
}

// The notice names the file once and gives the system's reason, nothing more.
void expectOneClearNotice(const RecordingStation &station, const QString &reason)
{
    ASSERT_EQ(station.failures.size(), 1) << station.failures.join(QLatin1Char('|')).toStdString();
    const QString text = station.notice->text();
    EXPECT_FALSE(station.notice->isHidden());
    ASSERT_FALSE(station.started.isEmpty());
    const QString file = QFileInfo(station.started.first()).fileName();
    EXPECT_EQ(text.count(file), 1) << text.toStdString();
    EXPECT_TRUE(text.contains(reason)) << text.toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("Input/output error"))) << text.toStdString();
}

// The file the session resumed in continues the first file's numbering.
void expectResumedInTheNextNumber(const RecordingStation &station)
{
    ASSERT_EQ(station.started.size(), 2) << station.started.join(QLatin1Char(' ')).toStdString();
    QString base = station.started.first();
    base.chop(static_cast<int>(qstrlen(SessionRecorder::kFileSuffix)));
    EXPECT_EQ(station.started.last(), base + QStringLiteral("-2") + QLatin1String(SessionRecorder::kFileSuffix));
}

// The file size limit of this process, restored when it goes.
class FileSizeLimit {
public:
    FileSizeLimit()
    {
        getrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, SIG_IGN); // a write past the limit fails with EFBIG instead
    }
    ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved_); }
    void set(rlim_t bytes)
    {
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    void lift() { setrlimit(RLIMIT_FSIZE, &saved_); }

private:
    rlimit saved_{};
};

// A tmpfs of `size` at `path` in a mount namespace of this process's own.
class SmallFilesystem {
public:
    SmallFilesystem(const QString &path, const char *size) : path_(path.toLocal8Bit())
    {
        if (::unshare(CLONE_NEWNS) != 0) {
            why_ = QStringLiteral("cannot make a mount namespace (unshare: %1); needs root").arg(qt_error_string(errno));
            return;
        }
        if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
            why_ = QStringLiteral("cannot make the mounts private: %1").arg(qt_error_string(errno));
            return;
        }
        const QByteArray options = QByteArray("size=") + size;
        if (::mount("tmpfs", path_.constData(), "tmpfs", 0, options.constData()) != 0) {
            why_ = QStringLiteral("cannot mount a tmpfs: %1").arg(qt_error_string(errno));
            return;
        }
        mounted_ = true;
    }
    ~SmallFilesystem()
    {
        if (mounted_) {
            ::umount2(path_.constData(), MNT_DETACH);
        }
    }
    bool mounted() const { return mounted_; }
    QString whyNot() const { return why_; }

private:
    QByteArray path_;
    bool mounted_ = false;
    QString why_;
};

} // namespace

TEST(FullDisk, ARealFullFilesystemLeavesOneIntactFileAndRecordingResumesWhenSpaceReturns)
{
    QTemporaryDir scratch;
    const QString mountPoint = scratch.filePath(QStringLiteral("small"));
    ASSERT_TRUE(QDir().mkpath(mountPoint));
    SmallFilesystem disk(mountPoint, "2m");
    if (!disk.mounted()) {
        GTEST_SKIP() << disk.whyNot().toStdString();
    }
    // A filler that takes most of the disk; removing it is the space returning.
    const QString filler = QDir(mountPoint).filePath(QStringLiteral("filler"));
    {
        QFile file(filler);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        ASSERT_EQ(file.write(QByteArray(1536 * 1024, 'f')), 1536 * 1024);
    }
    const QString folder = QDir(mountPoint).filePath(QStringLiteral("sessions"));
    RecordingStation station(folder);
    ASSERT_TRUE(station.open());
    ASSERT_TRUE(station.feedUntil([&] { return !station.failures.isEmpty(); }, 60000)) << "the disk never filled";
    // Two retries while the disk stays full.
    station.feedFor(2 * static_cast<int>(SessionRecorder::kRetryIntervalUs / 1000) + 500);
    EXPECT_EQ(sessionFiles(folder).size(), 1) << sessionFiles(folder).join(QLatin1Char(' ')).toStdString();
    expectOneClearNotice(station, QStringLiteral("No space left on device"));
    expectEveryFileIntact(folder);

    ASSERT_TRUE(QFile::remove(filler));
    ASSERT_TRUE(station.feedUntil([&] { return station.started.size() >= 2; }, 10000)) << "recording never resumed";
    station.feedFor(200);
    EXPECT_TRUE(station.notice->isHidden());
    expectResumedInTheNextNumber(station);
    EXPECT_EQ(sessionFiles(folder).size(), 2);
    station.window.session().close();
    expectEveryFileIntact(folder);
}

TEST(FullDisk, AWriteLimitMidRecordCutsThePartRecordAndRetriesLeaveNoFile)
{
    QTemporaryDir sessions;
    FileSizeLimit limit;
    RecordingStation station(sessions.path());
    ASSERT_TRUE(station.open());
    ASSERT_TRUE(station.feedUntil([&] { return !station.started.isEmpty(); }, 5000));
    station.feedFor(300);
    spin(100); // the last record is on disk
    const QString first = station.started.first();
    const qint64 before = QFileInfo(first).size();
    ASSERT_GT(before, 1000);
    // The disk fills 10 bytes into the next record: part of it is written.
    limit.set(static_cast<rlim_t>(before + 10));
    ASSERT_TRUE(station.feedUntil([&] { return !station.failures.isEmpty(); }, 5000));
    // Now even a header does not fit: each retry's file is cut inside it.
    limit.set(64);
    station.feedFor(2 * static_cast<int>(SessionRecorder::kRetryIntervalUs / 1000) + 500);
    EXPECT_EQ(sessionFiles(sessions.path()), QStringList{first});
    EXPECT_LE(QFileInfo(first).size(), before + 10);
    expectOneClearNotice(station, QStringLiteral("File too large"));
    expectEveryFileIntact(sessions.path());

    limit.lift();
    ASSERT_TRUE(station.feedUntil([&] { return station.started.size() >= 2; }, 10000)) << "recording never resumed";
    station.feedFor(200);
    EXPECT_TRUE(station.notice->isHidden());
    expectResumedInTheNextNumber(station);
    station.window.session().close();
    expectEveryFileIntact(sessions.path());
}
