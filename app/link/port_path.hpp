// The port a person named, as QSerialPort must be given it.
#ifndef RONNY_LINK_PORT_PATH_HPP
#define RONNY_LINK_PORT_PATH_HPP

#include <QString>

namespace ronny::link {

// QSerialPort reads a name without a leading '/' as one under /dev
// ("ttyUSB0" is /dev/ttyUSB0; on Windows "COM5" is a name), so a relative
// path ("runs/x/tty", "./tty": a name with a '/') is made absolute here
// against the working directory, as every other program reads it. Absolute
// paths and bare names are kept as they are.
QString serialPortPath(const QString &named);

} // namespace ronny::link

#endif
