// Where the maze that ships with the station is: installed under
// share/ronny/mazes next to the program, or in the source tree's
// resources/mazes when run from a build folder.
#ifndef RONNY_STATION_BUNDLED_MAZE_HPP
#define RONNY_STATION_BUNDLED_MAZE_HPP

#include <QString>

namespace ronny::station {

// The folders searched for bundled mazes, in order.
QStringList bundledMazeFolders();
// The path of the default bundled maze; empty when none is found.
QString bundledMazePath();

} // namespace ronny::station

#endif
