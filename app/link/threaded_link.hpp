// A Link whose worker runs on a QThread of its own. Calls from the GUI thread
// are queued to the worker; the worker's signals come back queued. This is
// the only place that starts and stops link threads.
#ifndef RONNY_LINK_THREADED_LINK_HPP
#define RONNY_LINK_THREADED_LINK_HPP

#include <QThread>
#include <functional>
#include <memory>

#include "link/link.hpp"
#include "link/link_worker.hpp"
#include "link/session_recorder.hpp"

namespace ronny::link {

class ThreadedLink : public Link {
    Q_OBJECT
public:
    // Takes ownership of the worker (which must have no parent).
    ThreadedLink(LinkWorker *worker, QObject *parent = nullptr);
    ~ThreadedLink() override;

    void open() override;
    void close() override;
    void write(const QByteArray &frame) override;

    // The worker, for observers that connect to its raw-traffic signals with
    // Qt::DirectConnection (they then run on the link thread).
    LinkWorker *worker() const { return worker_; }

    // Records this link's session (call before open()). The recorder lives
    // as long as the link, and ends only after the link thread has.
    void recordInto(std::unique_ptr<SessionRecorder> recorder);
    SessionRecorder *recorder() const { return recorder_.get(); }

protected:
    // Runs `call` on the link thread, queued after earlier calls.
    void onLinkThread(std::function<void()> call);

private:
    // GUI thread: delivers the events the worker has waiting.
    void takeEvents();

    QThread thread_;
    LinkWorker *worker_;
    std::unique_ptr<SessionRecorder> recorder_; // destroyed after the thread has ended
};

} // namespace ronny::link

#endif
