// The --maze FILE argument of the simulator commands.
#ifndef RONNY_CLI_MAZE_ARGUMENT_HPP
#define RONNY_CLI_MAZE_ARGUMENT_HPP

#include <optional>
#include <string>

#include "sim/maze.hpp"

namespace ronny::cli {

// The valid maze of a file, or nothing after printing each of its problems
// ("FILE:LINE:COLUMN: problem") to stderr.
std::optional<sim::Maze> loadMazeArgument(const std::string &path);

// Whether the arguments ask for help alone (-h or --help); prints `usage` then.
bool printedHelp(const std::vector<std::string> &args, const char *usage);

} // namespace ronny::cli

#endif
