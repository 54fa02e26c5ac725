#include "station/bundled_maze.hpp"

#include <QCoreApplication>
#include <QDir>

#include "os/program_folder.hpp"

namespace ronny::station {

namespace {
// The maze a new user sees first; any other maze in the folder is a fallback.
const QString kDefaultMaze = QStringLiteral(RONNY_DEFAULT_MAZE_NAME);
} // namespace

namespace {
QString bundledDataFolder(const QString &programDir, const char *kind)
{
    return QString::fromStdString(os::dataFolder(programDir.toStdString())) + QLatin1Char('/') + QLatin1String(kind);
}
} // namespace

QString bundledMazeFolder(const QString &programDir) { return bundledDataFolder(programDir, "mazes"); }

QString bundledRecordingFolder(const QString &programDir) { return bundledDataFolder(programDir, "recordings"); }

QString bundledRobotFolder(const QString &programDir) { return bundledDataFolder(programDir, "robots"); }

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
