// Where the maze and the sample recordings that ship with the station are:
// in mazes/ and recordings/ of the bundled data folder (os/program_folder.hpp,
// share/ronny beside the program's bin folder, installed or in the build tree).
#ifndef RONNY_STATION_BUNDLED_MAZE_HPP
#define RONNY_STATION_BUNDLED_MAZE_HPP

#include <QString>

namespace ronny::station {

// The folder of the bundled mazes for a program in `programDir`.
QString bundledMazeFolder(const QString &programDir);
// The path of the default bundled maze (any bundled maze when the default is
// missing) for a program in `programDir`, by default this program's folder;
// empty when none is found.
QString bundledMazePath(const QString &programDir);
QString bundledMazePath();
// The folder of the bundled robot profiles (docs/robot-profiles.md).
QString bundledRobotFolder(const QString &programDir);
// The folder of the bundled sample recordings for a program in `programDir`.
QString bundledRecordingFolder(const QString &programDir);

} // namespace ronny::station

#endif
