// The part of a link that runs on the link thread: it owns the byte source,
// decodes what crosses it with the shared protocol library (what arrives and
// what is sent, as two streams) and hands the decoded events to the GUI
// thread through a bounded queue (PendingEvents): eventsWaiting() wakes the
// GUI thread, which takes them with takeEvents().
//
// Subclasses (SerialWorker, SimWorker) implement start, stop and write; they
// call deliver() with every chunk of received bytes and noteSent() with
// every frame written to the robot.
#ifndef RONNY_LINK_LINK_WORKER_HPP
#define RONNY_LINK_LINK_WORKER_HPP

#include <QByteArray>
#include <QObject>
#include <QString>

#include "link/decoded_batch.hpp"
#include "link/link_state.hpp"
#include "link/pending_events.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::link {

class LinkWorker : public QObject {
    Q_OBJECT
public:
    explicit LinkWorker(ronny_dialect dialect, QObject *parent = nullptr);

    // Called on the link thread (queued by ThreadedLink).
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual void write(const QByteArray &frame) = 0;
    // Last call before the thread ends: release every resource.
    virtual void shutdown() { stop(); }

    // GUI thread: the events waiting (see PendingEvents::take).
    DecodedBatch takeEvents(bool &more) { return pending_.take(more); }

signals:
    // Events wait to be taken (emitted once until they all are).
    void eventsWaiting();
    void bytesWritten(qint64 bytes);
    void stateChanged(ronny::link::LinkState state, const QString &text);
    // Every chunk of bytes as it crosses the link, with its monotonic time in
    // microseconds: for observers on the link thread (a session recorder)
    // that connect with Qt::DirectConnection.
    void rawReceived(const QByteArray &bytes, qint64 monotonicUs);
    void rawSent(const QByteArray &bytes, qint64 monotonicUs);
    // On the link thread, after shutdown(), before the thread ends: for the
    // observers of the raw traffic to finish their work there.
    void shutDown();

protected:
    // Decodes a chunk of received bytes and emits one batch.
    void deliver(const QByteArray &bytes);
    // The byte stream ended (port lost or closed): a frame still incomplete
    // is reported as truncated, and the decoder starts afresh.
    void endOfStream();
    // Subclasses call this after writing bytes to the robot.
    void noteSent(const QByteArray &bytes);

private:
    // Stamps decoded events with their direction and session time.
    void emitBatch(recording::Direction direction, std::vector<ronny::Event> &events, int64_t atNs,
                   int64_t receivedBytes);

    ronny::Decoder received_;
    ronny::Decoder sent_;
    // Session time zero: when the link was made (it is opened at once).
    int64_t sessionStartNs_;
    std::vector<ronny::Event> scratch_;
    std::vector<recording::TimedEvent> stamped_;
    PendingEvents pending_;
};

} // namespace ronny::link

#endif
