#include "station/bundled_maze.hpp"

#include <QCoreApplication>
#include <QDir>

namespace ronny::station {

namespace {
// The maze a new user sees first; any other maze in the folder is a fallback.
const QString kDefaultMaze = QStringLiteral(RONNY_DEFAULT_MAZE_NAME);
} // namespace

QString bundledMazeFolder(const QString &programDir)
{
    return QDir::cleanPath(QDir(programDir).filePath(QStringLiteral(RONNY_DATA_FROM_PROGRAM "/mazes")));
}

QString bundledRecordingFolder(const QString &programDir)
{
    return QDir::cleanPath(QDir(programDir).filePath(QStringLiteral(RONNY_DATA_FROM_PROGRAM "/recordings")));
}

QString bundledMazePath(const QString &programDir)
{
    const QDir dir(bundledMazeFolder(programDir));
    if (dir.exists(kDefaultMaze)) {
        return dir.absoluteFilePath(kDefaultMaze);
    }
    const QStringList files = dir.entryList({QStringLiteral("*.txt")}, QDir::Files, QDir::Name);
    return files.isEmpty() ? QString() : dir.absoluteFilePath(files.first());
}

QString bundledMazePath() { return bundledMazePath(QCoreApplication::applicationDirPath()); }

} // namespace ronny::station
