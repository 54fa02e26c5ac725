#include "link/replay_cursor.hpp"

#include <QCoreApplication>
#include <QObject>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ronny::link {

std::unique_ptr<ReplayCursor> ReplayCursor::open(const QString &path, QString *error)
{
    const int fd = ::open(path.toLocal8Bit().constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (error) {
            *error = QCoreApplication::translate("ReplayCursor", "cannot read %1: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
        }
        return nullptr;
    }
    std::unique_ptr<ReplayCursor> cursor(new ReplayCursor(fd));
    cursor->restart();
    if (!cursor->stream_->readHeader()) {
        if (error) {
            const auto &damage = cursor->parser().damage();
            QString why = damage.empty() ? QCoreApplication::translate("ReplayCursor", "not a session recording")
                                         : QString::fromStdString(recording::describe(damage.front()));
            if (cursor->stream_->readFailed()) {
                why = QString::fromLocal8Bit(std::strerror(cursor->stream_->readError()));
            }
            *error = QCoreApplication::translate("ReplayCursor", "cannot replay %1: %2").arg(path, why);
        }
        return nullptr;
    }
    cursor->header_ = *cursor->parser().header();
    cursor->dialect_ = cursor->header_.dialect();
    cursor->decoder_ = std::make_unique<recording::TimedDecoder>(cursor->dialect_);
    return cursor;
}

ReplayCursor::ReplayCursor(int fd) : fd_(fd) {}

ReplayCursor::~ReplayCursor() { ::close(fd_); }

uint64_t ReplayCursor::fileSize() const
{
    struct stat status {};
    return ::fstat(fd_, &status) == 0 ? static_cast<uint64_t>(status.st_size) : 0;
}

void ReplayCursor::restart()
{
    ::lseek(fd_, 0, SEEK_SET);
    stream_ = std::make_unique<recording::RecordStream>(recording::RecordStream::readingDescriptor(fd_));
    decoder_ = std::make_unique<recording::TimedDecoder>(dialect_);
    clock_ = recording::PlayClock();
    pending_.clear();
    unassignedBytes_ = 0;
    taken_ = 0;
    finished_ = false;
}

const recording::TimedEvent *ReplayCursor::peek()
{
    while (pending_.empty()) {
        if (!readRecord()) {
            return nullptr;
        }
    }
    return &pending_.front().event;
}

void ReplayCursor::take(DecodedBatch &batch)
{
    if (!peek()) {
        return;
    }
    batch.events.push_back(std::move(pending_.front().event));
    batch.receivedBytes += pending_.front().receivedBytes;
    pending_.pop_front();
    ++taken_;
}

bool ReplayCursor::readRecord()
{
    if (finished_) {
        return false;
    }
    if (!stream_->next(record_)) {
        finished_ = true;
        decoder_->finish(decoded_);
        keepDecoded();
        return !pending_.empty();
    }
    bool shortened = false;
    record_.timeUs = clock_.timeOf(record_.timeUs, shortened);
    if (record_.direction == recording::Direction::Received) {
        unassignedBytes_ += static_cast<int64_t>(record_.bytes.size());
    }
    if (observer_) {
        observer_(record_);
    }
    decoder_->feed(record_, decoded_);
    keepDecoded();
    return true;
}

void ReplayCursor::keepDecoded()
{
    for (recording::TimedEvent &event : decoded_) {
        pending_.push_back({std::move(event), unassignedBytes_});
        unassignedBytes_ = 0;
    }
    decoded_.clear();
}

} // namespace ronny::link
