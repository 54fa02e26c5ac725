// The link-thread side of a serial port (USB adapter, Bluetooth SPP port,
// pseudo-terminal). When the port vanishes or fails while open, the worker
// says so and reopens it by itself with back-off until it returns or the user
// closes the link.
#ifndef RONNY_LINK_SERIAL_WORKER_HPP
#define RONNY_LINK_SERIAL_WORKER_HPP

#include <QSerialPort>
#include <QTimer>

#include "link/link_worker.hpp"
#include "link/reconnect_backoff.hpp"

namespace ronny::link {

class SerialWorker : public LinkWorker {
    Q_OBJECT
public:
    SerialWorker(QString portPath, qint32 baud, ronny_dialect dialect);

    void start() override;
    void stop() override;
    void write(const QByteArray &frame) override;

private:
    void readAvailable();
    void handleError(QSerialPort::SerialPortError error);
    void onLost(const QString &reason);
    void scheduleReconnect();
    void tryReconnect();
    bool openPort();

    QString portPath_;
    qint32 baud_;
    QSerialPort port_;
    QTimer reconnectTimer_;
    ReconnectBackoff backoff_;
    QString lossReason_;
};

} // namespace ronny::link

#endif
