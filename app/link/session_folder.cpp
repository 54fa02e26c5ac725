#include "link/session_folder.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "recording/side_files.hpp"

namespace ronny::link {

QStringList trimSessionFolder(const QString &directory, qint64 maxBytes, const QString &current)
{
    const QFileInfoList files =
        QDir(directory).entryInfoList({QStringLiteral("*.ronnyrec")}, QDir::Files, QDir::Name);
    qint64 total = 0;
    for (const QFileInfo &file : files) {
        total += file.size();
    }
    QStringList removed;
    for (const QFileInfo &file : files) {
        if (total <= maxBytes) {
            break;
        }
        if (file == QFileInfo(current) || !QFile::remove(file.absoluteFilePath())) {
            continue;
        }
        total -= file.size();
        removed << file.absoluteFilePath();
        for (const std::string &side : recording::sideFilesOf(file.absoluteFilePath().toStdString())) {
            QFile::remove(QString::fromStdString(side)); // its note, its report: nothing to keep them for
        }
    }
    return removed;
}

} // namespace ronny::link
