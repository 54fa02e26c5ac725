// What a user can do about a serial port error, with the section of
// docs/connecting.md that explains it. One place for all such hints, so every
// message that suggests a fix points at the right section.
#ifndef RONNY_LINK_SERIAL_ERROR_ADVICE_HPP
#define RONNY_LINK_SERIAL_ERROR_ADVICE_HPP

#include <QSerialPort>
#include <QString>

namespace ronny::link {

// The docs/connecting.md section (anchor) about an error; empty when none applies.
QString connectingSectionFor(QSerialPort::SerialPortError error);

// A sentence with the fix and the section, e.g. "Add yourself to the dialout
// group ... (see docs/connecting.md#serial-permissions-on-linux)."; empty
// when there is no advice for the error.
QString adviceFor(QSerialPort::SerialPortError error);

// Why a port could not be opened, in words that do not rely on errno
// (which Qt may report stale): "permission denied", "the device does not
// exist", "the port is busy"; adviceFor() adds the fix and its section.
// `qtText` is Qt's own text, used only when the error has no better name.
QString openFailureCause(QSerialPort::SerialPortError error, const QString &qtText);

// Why an open port stopped working. `deviceStillThere` says whether the
// path still names a device after the failure: a Bluetooth link or a USB
// adapter that goes away takes its device node with it.
QString lossCause(QSerialPort::SerialPortError error, bool deviceStillThere, const QString &qtText);

} // namespace ronny::link

#endif
