#include "link/link_worker.hpp"

#include "link/monotonic_clock.hpp"

namespace ronny::link {

LinkWorker::LinkWorker(ronny_dialect dialect, QObject *parent)
    : QObject(parent), received_(dialect), sent_(dialect), sessionStartNs_(monotonicNs())
{
    registerLinkMetaTypes();
}

void LinkWorker::deliver(const QByteArray &bytes)
{
    if (bytes.isEmpty()) {
        return;
    }
    const int64_t atNs = monotonicNs();
    emit rawReceived(bytes, atNs / 1000);
    received_.feed(reinterpret_cast<const uint8_t *>(bytes.constData()), static_cast<size_t>(bytes.size()),
                   scratch_);
    emitBatch(recording::Direction::Received, scratch_, atNs, bytes.size());
}

void LinkWorker::endOfStream()
{
    received_.finish(scratch_);
    if (!scratch_.empty()) {
        emitBatch(recording::Direction::Received, scratch_, monotonicNs(), 0);
    }
}

void LinkWorker::noteSent(const QByteArray &bytes)
{
    const int64_t atNs = monotonicNs();
    emit rawSent(bytes, atNs / 1000);
    sent_.feed(reinterpret_cast<const uint8_t *>(bytes.constData()), static_cast<size_t>(bytes.size()), scratch_);
    if (!scratch_.empty()) {
        emitBatch(recording::Direction::Sent, scratch_, atNs, 0);
    }
    emit bytesWritten(bytes.size());
}

void LinkWorker::emitBatch(recording::Direction direction, std::vector<ronny::Event> &events, int64_t atNs,
                           int64_t receivedBytes)
{
    const auto timeUs = static_cast<uint64_t>((atNs - sessionStartNs_) / 1000);
    for (ronny::Event &event : events) {
        stamped_.push_back({direction, timeUs, std::move(event)});
    }
    events.clear();
    if (pending_.add(stamped_, receivedBytes)) {
        emit eventsWaiting();
    }
}

} // namespace ronny::link
