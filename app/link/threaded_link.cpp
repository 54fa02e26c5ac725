#include "link/threaded_link.hpp"

#include <QMetaObject>

namespace ronny::link {

ThreadedLink::ThreadedLink(LinkWorker *worker, QObject *parent) : Link(parent), worker_(worker)
{
    thread_.setObjectName(QStringLiteral("ronny-link"));
    worker_->moveToThread(&thread_);
    // Worker -> GUI: these connections are queued because the worker lives
    // on another thread.
    connect(worker_, &LinkWorker::eventsWaiting, this, &ThreadedLink::takeEvents);
    connect(worker_, &LinkWorker::bytesWritten, this, &Link::bytesWritten);
    connect(worker_, &LinkWorker::stateChanged, this, &ThreadedLink::setState);
    thread_.start();
}

ThreadedLink::~ThreadedLink()
{
    // Release the port on its own thread, then end the thread; only then is
    // it safe to delete the worker from here.
    QMetaObject::invokeMethod(
        worker_,
        [worker = worker_] {
            worker->shutdown();
            emit worker->shutDown();
        },
        Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
    delete worker_;
}

void ThreadedLink::takeEvents()
{
    bool more = false;
    const DecodedBatch batch = worker_->takeEvents(more);
    if (more) {
        // The rest after what else waits on the GUI thread (input, painting).
        QMetaObject::invokeMethod(this, &ThreadedLink::takeEvents, Qt::QueuedConnection);
    }
    emit batchDecoded(batch);
}

void ThreadedLink::onLinkThread(std::function<void()> call)
{
    QMetaObject::invokeMethod(worker_, std::move(call), Qt::QueuedConnection);
}

void ThreadedLink::recordInto(std::unique_ptr<SessionRecorder> recorder)
{
    recorder_ = std::move(recorder);
    recorder_->observe(worker_);
}

void ThreadedLink::open()
{
    onLinkThread([worker = worker_] { worker->start(); });
}

void ThreadedLink::close()
{
    onLinkThread([worker = worker_] { worker->stop(); });
}

void ThreadedLink::write(const QByteArray &frame)
{
    onLinkThread([worker = worker_, frame] { worker->write(frame); });
}

} // namespace ronny::link
