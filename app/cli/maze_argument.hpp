// The --maze FILE argument of the simulator commands.
#ifndef RONNY_CLI_MAZE_ARGUMENT_HPP
#define RONNY_CLI_MAZE_ARGUMENT_HPP

#include <optional>
#include <string>

#include "sim/maze.hpp"

namespace ronny::cli {

// The valid maze of a file, or nothing after printing its problems
// ("ronny COMMAND: FILE:LINE:COLUMN: problem", the first 20 and a count) to
// stderr; without a command the lines start with the file.
std::optional<sim::Maze> loadMazeArgument(const std::string &path, const char *command = nullptr);

// Whether the arguments ask for help alone (-h or --help); prints `usage` then.
bool printedHelp(const std::vector<std::string> &args, const char *usage);

} // namespace ronny::cli

#endif
