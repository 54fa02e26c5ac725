#include "station/bundled_maze.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace ronny::station {

namespace {
// The maze a new user sees first; any other maze in the folder is a fallback.
const QString kDefaultMaze = QStringLiteral(RONNY_DEFAULT_MAZE_NAME);
} // namespace

QStringList bundledMazeFolders()
{
    QStringList folders;
    const QDir programDir(QCoreApplication::applicationDirPath());
    folders << programDir.absoluteFilePath(QStringLiteral("../share/ronny/mazes"));
#ifdef RONNY_BUILD_TREE_MAZE_DIR
    folders << QStringLiteral(RONNY_BUILD_TREE_MAZE_DIR);
#endif
    return folders;
}

QString bundledMazePath()
{
    for (const QString &folder : bundledMazeFolders()) {
        const QDir dir(folder);
        if (dir.exists(kDefaultMaze)) {
            return dir.absoluteFilePath(kDefaultMaze);
        }
        const QStringList files = dir.entryList(QDir::Files, QDir::Name);
        if (!files.isEmpty()) {
            return dir.absoluteFilePath(files.first());
        }
    }
    return QString();
}

} // namespace ronny::station
