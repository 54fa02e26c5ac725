#include "link/session_recorder.hpp"

#include <QDateTime>
#include <QDir>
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

SessionRecorder::SessionRecorder(QString directory, const LinkDescription &link, QString appVersion)
    : directory_(std::move(directory))
{
    header_.appVersion = appVersion.toStdString();
    header_.link = link.kind.toStdString();
    for (const auto &setting : link.settings) {
        header_.linkSettings.emplace_back(setting.first.toStdString(), setting.second.toStdString());
    }
}

SessionRecorder::~SessionRecorder() = default;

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
}

bool SessionRecorder::createFile()
{
    if (!QDir().mkpath(directory_)) {
        failed_ = true;
        emit recordingFailed(tr("cannot create the session folder %1").arg(directory_));
        return false;
    }
    const QString base = QDir(directory_).filePath(sessionBaseName());
    for (int attempt = 1; attempt <= kMaxNameAttempts; ++attempt) {
        const QString path = attempt == 1 ? base + kFileSuffix : QStringLiteral("%1-%2%3").arg(base).arg(attempt).arg(kFileSuffix);
        try {
            writer_ = std::make_unique<recording::Writer>(path.toStdString(), header_,
                                                          recording::Writer::Mode::CreateNew);
            emit recordingStarted(path);
            return true;
        } catch (const std::system_error &error) {
            if (error.code() != std::errc::file_exists) {
                failed_ = true;
                emit recordingFailed(tr("cannot create %1: %2").arg(path, QString::fromLocal8Bit(error.what())));
                return false;
            }
        } catch (const std::invalid_argument &error) {
            failed_ = true;
            emit recordingFailed(tr("cannot record this link: %1").arg(QString::fromLocal8Bit(error.what())));
            return false;
        }
    }
    failed_ = true;
    emit recordingFailed(tr("too many sessions named %1").arg(base));
    return false;
}

void SessionRecorder::record(recording::Direction direction, const QByteArray &bytes, qint64 monotonicUs)
{
    if (failed_ || bytes.isEmpty()) {
        return;
    }
    if (!writer_ && !createFile()) {
        return;
    }
    const uint64_t timeUs = writer_->sessionTimeUs(steadyTimeFromUs(monotonicUs));
    if (!writer_->appendAt(direction, timeUs, reinterpret_cast<const uint8_t *>(bytes.constData()),
                           static_cast<std::size_t>(bytes.size()))) {
        failed_ = true;
        emit recordingFailed(tr("recording stopped: %1").arg(QString::fromStdString(writer_->error())));
    }
}

} // namespace ronny::link
