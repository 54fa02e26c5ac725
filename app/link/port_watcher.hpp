// Watches the serial ports the system lists (QSerialPortInfo) and reports when
// one appears or vanishes, e.g. a USB adapter plugged in or /dev/rfcomm0
// bound. Qt has no notification for this, so the list is read again
// - when /dev changes (where there is a /dev: ports are device nodes there),
//   and every 10 s in case a change went unseen;
// - every 1.5 s where there is no /dev (Windows).
// One read can take tens of milliseconds (it scans /sys), so it runs on a
// thread of its own and never holds up the GUI.
#ifndef RONNY_LINK_PORT_WATCHER_HPP
#define RONNY_LINK_PORT_WATCHER_HPP

#include <QObject>
#include <QStringList>
#include <QFileSystemWatcher>
#include <QThread>
#include <QTimer>

namespace ronny::link {

class PortWatcher : public QObject {
    Q_OBJECT
public:
    static constexpr int kPollIntervalMs = 1500;       // without /dev
    static constexpr int kSafetyPollIntervalMs = 10000; // with /dev watched
    static constexpr int kSettleMs = 250; // a burst of /dev changes gives one read

    // `deviceFolder`: where device nodes appear (tests give a folder of
    // their own); no folder or a missing one means polling every 1.5 s.
    explicit PortWatcher(const QString &deviceFolder = QStringLiteral("/dev"), QObject *parent = nullptr);
    ~PortWatcher() override;

    // System paths of the ports listed at the last poll ("/dev/ttyUSB0",
    // "COM3"), sorted; empty until the first poll has answered.
    QStringList ports() const { return ports_; }
    // Asks for a poll now (the answer arrives as portsChanged, if different).
    void refresh();

    // One poll, on the calling thread.
    static QStringList listPorts();

signals:
    void portsChanged(const QStringList &ports);
    // Every answered read, changed or not.
    void portsRead();

private:
    void apply(const QStringList &found);

    QThread thread_;
    QObject *poller_;
    QFileSystemWatcher *devWatcher_ = nullptr;
    QTimer *settle_;
    QStringList ports_;
};

} // namespace ronny::link

#endif
