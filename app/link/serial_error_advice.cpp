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

} // namespace ronny::link
