#include "link/replay_scan.hpp"

#include <algorithm>

namespace ronny::link {

ReplayScan::ReplayScan(std::unique_ptr<ReplayCursor> cursor, QObject *parent)
    : QObject(parent), cursor_(std::move(cursor)), fileSize_(cursor_->fileSize()), progressTimer_(this)
{
    // Only the thread touches cursor_ and timeline_ until it has finished.
    thread_.reset(QThread::create([this] { timeline_ = ReplayTimeline::scan(*cursor_, &control_); }));
    thread_->setObjectName(QStringLiteral("replay scan"));
    // Queued: `finished` comes from the scan's thread, this object lives on ours.
    connect(thread_.get(), &QThread::finished, this, &ReplayScan::onThreadFinished);
    connect(&progressTimer_, &QTimer::timeout, this, [this] {
        const int now = percent();
        if (now != lastPercent_) {
            lastPercent_ = now;
            emit progress(now);
        }
    });
    progressTimer_.start(kProgressIntervalMs);
    thread_->start();
}

ReplayScan::~ReplayScan()
{
    control_.cancelled.store(true, std::memory_order_relaxed);
    thread_->wait();
}

int ReplayScan::percent() const
{
    if (finished_) {
        return 100;
    }
    if (fileSize_ == 0) {
        return 0;
    }
    const uint64_t read = control_.bytesRead.load(std::memory_order_relaxed);
    return static_cast<int>(std::min<uint64_t>(99, read * 100 / fileSize_));
}

void ReplayScan::onThreadFinished()
{
    progressTimer_.stop();
    finished_ = true;
    cursor_->restart();
    emit finished();
}

} // namespace ronny::link
