#include "tests/support/session_files.hpp"

#include <QDir>

#include "recording/writer.hpp"
#include "tests/support/robot_frames.hpp"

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

bool writeSessionFile(const QString &path, const std::string &link, const std::pair<std::string, std::string> &setting,
                      uint64_t lastUs, int64_t startUnixUs)
{
    recording::SessionHeader header;
    header.link = link;
    header.linkSettings = {setting};
    header.startUnixUs = startUnixUs;
    recording::Writer writer(path.toStdString(), header, recording::Writer::Mode::Replace);
    const QByteArray frame = positionFrame(1, 1);
    for (uint64_t t = 0; t <= lastUs; t += 500000) {
        if (!writer.appendAt(recording::Direction::Received, t, reinterpret_cast<const uint8_t *>(frame.constData()),
                             static_cast<std::size_t>(frame.size()))) {
            return false;
        }
    }
    return true;
}

} // namespace ronny::test
