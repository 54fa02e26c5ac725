// A maze file named on a command line (`ronny sim|mission|emu --maze FILE`,
// `ronny-emu`): the maze, or its problems told on stderr.
#ifndef RONNY_SIM_MAZE_ARGUMENT_HPP
#define RONNY_SIM_MAZE_ARGUMENT_HPP

#include <optional>
#include <string>

#include "sim/maze.hpp"

namespace ronny::sim {

// The valid maze of a file, or nothing after printing its problems to
// stderr, one line each ("FILE:LINE:COLUMN: problem", the first 20 and a
// count) after `prefix` (a program's "ronny sim: ").
std::optional<Maze> loadMazeArgument(const std::string &path, const std::string &prefix = {});

} // namespace ronny::sim

#endif
