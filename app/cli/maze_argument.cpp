#include "cli/maze_argument.hpp"

#include <cstdio>
#include <vector>

#include "sim/maze_load.hpp"

namespace ronny::cli {

std::optional<sim::Maze> loadMazeArgument(const std::string &path, const char *command)
{
    std::vector<std::string> problems;
    auto maze = sim::loadValidMaze(path, problems);
    if (!maze) {
        for (const std::string &problem : problems) {
            if (command)
                std::fprintf(stderr, "ronny %s: ", command);
            std::fprintf(stderr, "%s\n", problem.c_str());
        }
    }
    return maze;
}

bool printedHelp(const std::vector<std::string> &args, const char *usage)
{
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::fputs(usage, stdout);
        return true;
    }
    return false;
}

} // namespace ronny::cli
