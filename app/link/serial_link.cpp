#include "link/serial_link.hpp"

#include "link/port_path.hpp"
#include "link/serial_worker.hpp"

namespace ronny::link {

SerialLink::SerialLink(const QString &portPath, qint32 baud, ronny_dialect dialect, QObject *parent)
    : ThreadedLink(new SerialWorker(serialPortPath(portPath), baud, dialect), parent),
      portPath_(serialPortPath(portPath)), baud_(baud), dialect_(dialect)
{
}

QString SerialLink::name() const { return tr("%1 at %2 baud").arg(portPath_).arg(baud_); }

LinkDescription SerialLink::description() const
{
    const QString dialect = dialect_ == RONNY_DIALECT_2015 ? QStringLiteral("2015") : QStringLiteral("standard");
    return {QStringLiteral("serial"),
            {{QStringLiteral("port"), portPath_},
             {QStringLiteral("baud"), QString::number(baud_)},
             {QStringLiteral("dialect"), dialect}}};
}

} // namespace ronny::link
