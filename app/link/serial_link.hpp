// A Link over a serial port: a USB adapter, the robot's Bluetooth SPP port
// (/dev/rfcomm0, COM5, /dev/cu.*), or a pseudo-terminal from `ronny sim --pty`.
#ifndef RONNY_LINK_SERIAL_LINK_HPP
#define RONNY_LINK_SERIAL_LINK_HPP

#include "link/threaded_link.hpp"

namespace ronny::link {

class SerialLink : public ThreadedLink {
    Q_OBJECT
public:
    static constexpr qint32 kDefaultBaud = 115200;

    // A relative portPath is taken against the working directory (port_path.hpp).
    SerialLink(const QString &portPath, qint32 baud = kDefaultBaud,
               ronny_dialect dialect = RONNY_DIALECT_STANDARD, QObject *parent = nullptr);

    QString name() const override;
    LinkDescription description() const override;
    QString portPath() const { return portPath_; }
    qint32 baud() const { return baud_; }
    ronny_dialect dialect() const { return dialect_; }

private:
    QString portPath_;
    qint32 baud_;
    ronny_dialect dialect_;
};

} // namespace ronny::link

#endif
