#include "link/link_worker.hpp"

#include "link/monotonic_clock.hpp"

namespace ronny::link {

LinkWorker::LinkWorker(ronny_dialect dialect, QObject *parent)
    : QObject(parent), decoder_(dialect)
{
    registerLinkMetaTypes();
}

void LinkWorker::deliver(const QByteArray &bytes)
{
    if (bytes.isEmpty()) {
        return;
    }
    DecodedBatch batch;
    batch.receivedAtNs = monotonicNs();
    batch.bytes = bytes.size();
    emit rawReceived(bytes, batch.receivedAtNs / 1000);
    decoder_.feed(reinterpret_cast<const uint8_t *>(bytes.constData()),
                  static_cast<size_t>(bytes.size()), batch.events);
    emit batchReady(batch);
}

void LinkWorker::endOfStream()
{
    DecodedBatch batch;
    batch.receivedAtNs = monotonicNs();
    decoder_.finish(batch.events);
    if (!batch.events.empty()) {
        emit batchReady(batch);
    }
}

void LinkWorker::noteSent(const QByteArray &bytes)
{
    emit rawSent(bytes, monotonicNs() / 1000);
    emit bytesWritten(bytes.size());
}

} // namespace ronny::link
