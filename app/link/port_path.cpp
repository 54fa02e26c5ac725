#include "link/port_path.hpp"

#include <QDir>

namespace ronny::link {

QString serialPortPath(const QString &named)
{
    if (!named.contains(QLatin1Char('/')) || QDir::isAbsolutePath(named)) {
        return named;
    }
    return QDir::cleanPath(QDir::current().absoluteFilePath(named));
}

} // namespace ronny::link
