#include "link/serial_error_advice.hpp"

#include <QCoreApplication>

namespace ronny::link {

QString connectingSectionFor(QSerialPort::SerialPortError error)
{
    switch (error) {
    case QSerialPort::PermissionError:
        return QStringLiteral("serial-permissions-on-linux");
    case QSerialPort::DeviceNotFoundError:
        return QStringLiteral("the-port-does-not-exist");
    case QSerialPort::OpenError:
        return QStringLiteral("the-port-is-busy");
    case QSerialPort::ResourceError:
        return QStringLiteral("the-connection-drops");
    default:
        return QString();
    }
}

QString adviceFor(QSerialPort::SerialPortError error)
{
    QString fix;
    switch (error) {
    case QSerialPort::PermissionError:
        fix = QCoreApplication::translate("SerialErrorAdvice",
                                          "Add yourself to the dialout group and log in again");
        break;
    case QSerialPort::DeviceNotFoundError:
        fix = QCoreApplication::translate(
            "SerialErrorAdvice", "Check that the robot is paired and its port bound (rfcomm bind)");
        break;
    case QSerialPort::OpenError:
        fix = QCoreApplication::translate("SerialErrorAdvice",
                                          "Close the other program that has the port open");
        break;
    case QSerialPort::ResourceError:
        fix = QCoreApplication::translate(
            "SerialErrorAdvice", "Check the robot's power and Bluetooth range; the station retries by itself");
        break;
    default:
        return QString();
    }
    return QCoreApplication::translate("SerialErrorAdvice", "%1 (see docs/connecting.md#%2).")
        .arg(fix, connectingSectionFor(error));
}

namespace {
QString see(QSerialPort::SerialPortError error)
{
    return QStringLiteral("see docs/connecting.md#%1").arg(connectingSectionFor(error));
}
} // namespace

QString openFailureCause(QSerialPort::SerialPortError error, const QString &qtText)
{
    switch (error) {
    case QSerialPort::PermissionError:
        return QCoreApplication::translate("SerialErrorAdvice", "permission denied");
    case QSerialPort::DeviceNotFoundError:
        return QCoreApplication::translate("SerialErrorAdvice", "the device does not exist");
    case QSerialPort::OpenError:
        return QCoreApplication::translate("SerialErrorAdvice", "the port is busy");
    case QSerialPort::UnsupportedOperationError:
        return QCoreApplication::translate("SerialErrorAdvice", "this is not a serial port (%1)").arg(qtText);
    default:
        return qtText;
    }
}

QString lossCause(QSerialPort::SerialPortError error, bool deviceStillThere, const QString &qtText)
{
    if (!deviceStillThere) {
        return QCoreApplication::translate("SerialErrorAdvice", "the device disappeared");
    }
    switch (error) {
    case QSerialPort::ResourceError:
        return QCoreApplication::translate("SerialErrorAdvice", "the device stopped answering (the other end hung up)");
    case QSerialPort::PermissionError:
        return QCoreApplication::translate("SerialErrorAdvice", "permission denied: %1").arg(see(error));
    case QSerialPort::ReadError:
        return QCoreApplication::translate("SerialErrorAdvice", "reading from the device failed");
    case QSerialPort::WriteError:
        return QCoreApplication::translate("SerialErrorAdvice", "writing to the device failed");
    default:
        return qtText;
    }
}

} // namespace ronny::link
