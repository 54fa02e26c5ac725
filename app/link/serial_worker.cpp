#include "link/serial_worker.hpp"

#include <QFileInfo>

#include "link/serial_error_advice.hpp"

namespace ronny::link {

namespace {
QString seconds(int ms) { return QString::number(ms / 1000.0, 'g', 2) + QStringLiteral(" s"); }

// Errors after which the port is unusable until reopened.
bool isFatal(QSerialPort::SerialPortError error)
{
    switch (error) {
    case QSerialPort::NoError:
    case QSerialPort::TimeoutError:
        return false;
    default:
        return true;
    }
}
} // namespace

SerialWorker::SerialWorker(QString portPath, qint32 baud, ronny_dialect dialect)
    : LinkWorker(dialect), portPath_(std::move(portPath)), baud_(baud), port_(this),
      reconnectTimer_(this)
{
    reconnectTimer_.setSingleShot(true);
    connect(&reconnectTimer_, &QTimer::timeout, this, &SerialWorker::tryReconnect);
    connect(&port_, &QSerialPort::readyRead, this, &SerialWorker::readAvailable);
    connect(&port_, &QSerialPort::errorOccurred, this, &SerialWorker::handleError);
}

bool SerialWorker::openPort()
{
    port_.setPortName(portPath_);
    if (!port_.open(QIODevice::ReadWrite)) {
        return false;
    }
    // 8N1 without flow control: the robot's Bluetooth module's UART setting.
    const bool configured = port_.setBaudRate(baud_) && port_.setDataBits(QSerialPort::Data8) &&
                            port_.setParity(QSerialPort::NoParity) &&
                            port_.setStopBits(QSerialPort::OneStop) &&
                            port_.setFlowControl(QSerialPort::NoFlowControl);
    if (!configured) {
        port_.close();
        return false;
    }
    return true;
}

void SerialWorker::start()
{
    if (port_.isOpen()) {
        return;
    }
    reconnectTimer_.stop();
    backoff_.reset();
    emit stateChanged(LinkState::Opening, tr("Opening %1 at %2 baud...").arg(portPath_).arg(baud_));
    if (!openPort()) {
        const QString advice = adviceFor(port_.error());
        emit stateChanged(LinkState::Failed,
                          tr("Could not open %1: %2.%3")
                              .arg(portPath_, openFailureCause(port_.error(), port_.errorString()),
                                   advice.isEmpty() ? QString() : QLatin1Char(' ') + advice));
        return;
    }
    emit stateChanged(LinkState::Open, tr("Port %1 open at %2 baud.").arg(portPath_).arg(baud_));
}

void SerialWorker::stop()
{
    reconnectTimer_.stop();
    if (port_.isOpen()) {
        port_.close();
    }
    endOfStream();
    emit stateChanged(LinkState::Closed, tr("Port %1 closed.").arg(portPath_));
}

void SerialWorker::write(const QByteArray &frame)
{
    if (!port_.isOpen() || frame.isEmpty()) {
        return;
    }
    if (port_.write(frame) == frame.size()) {
        noteSent(frame);
    }
}

void SerialWorker::readAvailable()
{
    deliver(port_.readAll());
}

void SerialWorker::handleError(QSerialPort::SerialPortError error)
{
    if (!isFatal(error) || !port_.isOpen()) {
        return;
    }
    // Qt's text carries whatever errno was left over ("File exists"): name
    // the cause from what is known now instead.
    onLost(lossCause(error, QFileInfo::exists(portPath_), port_.errorString()));
}

void SerialWorker::onLost(const QString &reason)
{
    lossReason_ = reason;
    // Read what is still buffered: nothing received may be lost.
    deliver(port_.readAll());
    port_.close();
    port_.clearError();
    endOfStream();
    backoff_.reset();
    scheduleReconnect();
}

void SerialWorker::scheduleReconnect()
{
    const int delay = backoff_.nextDelayMs();
    emit stateChanged(LinkState::Lost,
                      tr("Connection to %1 lost (%2). Reconnecting in %3 (attempt %4)...")
                          .arg(portPath_, lossReason_, seconds(delay))
                          .arg(backoff_.attempts()));
    reconnectTimer_.start(delay);
}

void SerialWorker::tryReconnect()
{
    if (!openPort()) {
        port_.clearError();
        scheduleReconnect();
        return;
    }
    emit stateChanged(LinkState::Open, tr("Reconnected to %1 at %2 baud.").arg(portPath_).arg(baud_));
}

} // namespace ronny::link
