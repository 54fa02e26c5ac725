#include "tests/support/session_files.hpp"

#include <QDir>

namespace ronny::test {

QByteArray bytesOf(const recording::Recording &recording, recording::Direction direction)
{
    QByteArray all;
    for (const auto &record : recording.records) {
        if (record.direction == direction) {
            all.append(reinterpret_cast<const char *>(record.bytes.data()), static_cast<qsizetype>(record.bytes.size()));
        }
    }
    return all;
}

QStringList sessionFiles(const QString &directory)
{
    QDir dir(directory);
    QStringList paths;
    for (const QString &name : dir.entryList({QStringLiteral("*.ronnyrec")}, QDir::Files, QDir::Name)) {
        paths << dir.filePath(name);
    }
    return paths;
}

} // namespace ronny::test
