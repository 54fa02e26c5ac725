#include "link/session_recorder.hpp"

#include "link/session_folder.hpp"

#include <QDateTime>
#include <QDir>
#include <QThread>
#include <cerrno>
#include <chrono>
#include <system_error>

namespace ronny::link {

namespace {
// Two sessions may start within one second (a quick reconnect): the second
// gets "-2", and so on.
constexpr int kMaxNameAttempts = 100;

std::chrono::steady_clock::time_point steadyTimeFromUs(qint64 monotonicUs)
{
    return std::chrono::steady_clock::time_point(std::chrono::microseconds(monotonicUs));
}
} // namespace

QString sessionBaseName()
{
    return QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd_HH-mm-ss"));
}

SessionRecorder::SessionRecorder(QString directory, const LinkDescription &link, QString appVersion,
                                 RecordingLimits limits)
    : directory_(std::move(directory)), limits_(limits)
{
    header_.appVersion = appVersion.toStdString();
    header_.link = link.kind.toStdString();
    for (const auto &setting : link.settings) {
        header_.linkSettings.emplace_back(setting.first.toStdString(), setting.second.toStdString());
    }
}

SessionRecorder::~SessionRecorder()
{
    // The link thread has ended (see ThreadedLink): nothing runs concurrently.
    closeFile();
}

void SessionRecorder::observe(LinkWorker *worker)
{
    connect(
        worker, &LinkWorker::rawReceived, this,
        [this](const QByteArray &bytes, qint64 us) { record(recording::Direction::Received, bytes, us); },
        Qt::DirectConnection);
    connect(
        worker, &LinkWorker::rawSent, this,
        [this](const QByteArray &bytes, qint64 us) { record(recording::Direction::Sent, bytes, us); },
        Qt::DirectConnection);
    flushTimer_ = std::make_unique<QTimer>();
    flushTimer_->setSingleShot(true);
    flushTimer_->setInterval(static_cast<int>(recording::CoalescingWriter::kMaxSpanUs / 1000));
    flushTimer_->moveToThread(worker->thread());
    connect(flushTimer_.get(), &QTimer::timeout, flushTimer_.get(), [this] { flushPending(); });
    // Before the link thread ends: the pending record is written and the
    // timer stopped on its own thread.
    connect(worker, &LinkWorker::shutDown, this, [this] { closeFile(); }, Qt::DirectConnection);
}

void SessionRecorder::flushPending()
{
    if (coalescer_ && !coalescer_->flush()) {
        fail(tr("cannot write %1").arg(QString::fromStdString(writer_->error())), writer_->errorCode());
    }
}

void SessionRecorder::closeFile()
{
    if (flushTimer_ && flushTimer_->thread() == QThread::currentThread()) {
        flushTimer_->stop();
    }
    flushPending();
    coalescer_.reset();
    writer_.reset();
}

void SessionRecorder::fail(const QString &reason, int code)
{
    coalescer_.reset();
    writer_.reset();
    failed_ = true;
    const bool toldAlready = code != 0 ? code == lastCode_ : reason == lastReason_;
    lastReason_ = reason;
    lastCode_ = code;
    if (!toldAlready) {
        emit recordingFailed(reason);
    }
}

bool SessionRecorder::createFile()
{
    if (!QDir().mkpath(directory_)) {
        fail(tr("cannot create the session folder %1").arg(directory_), 0);
        return false;
    }
    if (sessionBase_.isEmpty()) {
        sessionBase_ = QDir(directory_).filePath(sessionBaseName());
    }
    for (int attempt = 1; attempt <= kMaxNameAttempts; ++attempt) {
        const QString path = attempt == 1 ? sessionBase_ + kFileSuffix
                                          : QStringLiteral("%1-%2%3").arg(sessionBase_).arg(attempt).arg(kFileSuffix);
        try {
            writer_ = std::make_unique<recording::Writer>(path.toStdString(), header_,
                                                          recording::Writer::Mode::CreateNew);
            coalescer_ = std::make_unique<recording::CoalescingWriter>(*writer_);
            failed_ = false;
            lastReason_.clear();
            lastCode_ = 0;
            trimSessionFolder(directory_, limits_.folderBytes, path);
            emit recordingStarted(path);
            return true;
        } catch (const std::system_error &error) {
            // what() is "PATH: REASON".
            if (error.code() != std::errc::file_exists) {
                fail(tr("cannot create %1").arg(QString::fromLocal8Bit(error.what())), error.code().value());
                return false;
            }
        } catch (const std::invalid_argument &error) {
            fail(tr("cannot record this link: %1").arg(QString::fromLocal8Bit(error.what())), 0);
            return false;
        }
    }
    fail(tr("too many sessions named %1").arg(sessionBase_), 0);
    return false;
}

void SessionRecorder::record(recording::Direction direction, const QByteArray &bytes, qint64 monotonicUs)
{
    if (bytes.isEmpty()) {
        return;
    }
    if (!writer_) {
        // After a failure, a new file is tried now and then, not per chunk.
        if (failed_ && monotonicUs - lastAttemptUs_ < kRetryIntervalUs) {
            return;
        }
        lastAttemptUs_ = monotonicUs;
        if (!createFile()) {
            return;
        }
    }
    const uint64_t timeUs = writer_->sessionTimeUs(steadyTimeFromUs(monotonicUs));
    if (!coalescer_->append(direction, timeUs, reinterpret_cast<const uint8_t *>(bytes.constData()),
                            static_cast<std::size_t>(bytes.size()))) {
        fail(tr("cannot write %1").arg(QString::fromStdString(writer_->error())), writer_->errorCode());
        return;
    }
    if (static_cast<qint64>(writer_->bytesWritten()) >= limits_.sessionBytes) {
        closeFile(); // the next chunk starts the session's next file
        sessionBase_.clear();
        return;
    }
    if (coalescer_->hasPending() && flushTimer_ && !flushTimer_->isActive()) {
        flushTimer_->start();
    }
}

} // namespace ronny::link
