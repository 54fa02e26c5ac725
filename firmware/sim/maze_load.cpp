#include "sim/maze_load.hpp"

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"

namespace ronny::sim {

std::optional<Maze> loadValidMaze(const std::string &path, std::vector<std::string> &problems)
{
    MazeReadResult read = readMazeFile(path);
    std::vector<MazeProblem> found = read.problems;
    if (read.maze) {
        found = checkMaze(*read.maze);
    }
    for (std::string &line : describeProblems(found, path))
        problems.push_back(std::move(line));
    if (!found.empty())
        return std::nullopt;
    return read.maze;
}

} // namespace ronny::sim
