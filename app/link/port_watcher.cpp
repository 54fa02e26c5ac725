#include "link/port_watcher.hpp"

#include <QMetaObject>
#include <QFileInfo>
#include <QSerialPortInfo>

namespace ronny::link {

PortWatcher::PortWatcher(const QString &deviceFolder, QObject *parent)
    : QObject(parent), poller_(new QObject), settle_(new QTimer(this))
{
    thread_.setObjectName(QStringLiteral("ronny-ports"));
    settle_->setSingleShot(true);
    settle_->setInterval(kSettleMs);
    connect(settle_, &QTimer::timeout, this, &PortWatcher::refresh);
    const bool hasDeviceFolder = !deviceFolder.isEmpty() && QFileInfo(deviceFolder).isDir();
    if (hasDeviceFolder) {
        devWatcher_ = new QFileSystemWatcher({deviceFolder}, this);
        connect(devWatcher_, &QFileSystemWatcher::directoryChanged, settle_, qOverload<>(&QTimer::start));
    }
    auto *timer = new QTimer(poller_);
    timer->setInterval(hasDeviceFolder ? kSafetyPollIntervalMs : kPollIntervalMs);
    poller_->moveToThread(&thread_);
    connect(timer, &QTimer::timeout, poller_, [this] { refresh(); });
    thread_.start();
    QMetaObject::invokeMethod(timer, qOverload<>(&QTimer::start), Qt::QueuedConnection);
    refresh();
}

PortWatcher::~PortWatcher()
{
    // The poller and its timer die on their own thread, then the thread ends.
    QMetaObject::invokeMethod(poller_, [this] { delete poller_; }, Qt::BlockingQueuedConnection);
    thread_.quit();
    thread_.wait();
}

QStringList PortWatcher::listPorts()
{
    QStringList found;
    const auto infos = QSerialPortInfo::availablePorts();
    for (const QSerialPortInfo &info : infos) {
        found.append(info.systemLocation());
    }
    found.sort();
    return found;
}

void PortWatcher::refresh()
{
    // Poll on the watcher thread; the answer comes back queued. A watcher
    // already destroyed by then drops it (Qt discards events of deleted
    // receivers).
    QMetaObject::invokeMethod(
        poller_,
        [this] {
            const QStringList found = listPorts();
            QMetaObject::invokeMethod(this, [this, found] { apply(found); }, Qt::QueuedConnection);
        },
        Qt::QueuedConnection);
}

void PortWatcher::apply(const QStringList &found)
{
    emit portsRead();
    if (found != ports_) {
        ports_ = found;
        emit portsChanged(ports_);
    }
}

} // namespace ronny::link
