// Reading a maze file that must also pass the track rules: what the
// simulator's tools need before they run a robot in it.
#ifndef RONNY_SIM_MAZE_LOAD_HPP
#define RONNY_SIM_MAZE_LOAD_HPP

#include <optional>
#include <string>
#include <vector>

#include "sim/maze.hpp"

namespace ronny::sim {

// The maze of a file, or nothing with one "FILE:LINE:COLUMN: problem" line
// per problem in `problems`.
std::optional<Maze> loadValidMaze(const std::string &path, std::vector<std::string> &problems);

} // namespace ronny::sim

#endif
