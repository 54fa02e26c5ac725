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

} // namespace ronny::link

#endif
