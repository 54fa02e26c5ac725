#include "sim/maze_argument.hpp"

#include <cstdio>
#include <vector>

#include "sim/maze_load.hpp"

namespace ronny::sim {

std::optional<Maze> loadMazeArgument(const std::string &path, const std::string &prefix)
{
    std::vector<std::string> problems;
    auto maze = loadValidMaze(path, problems);
    if (!maze) {
        for (const std::string &problem : problems)
            std::fprintf(stderr, "%s%s\n", prefix.c_str(), problem.c_str());
    }
    return maze;
}

} // namespace ronny::sim
