// Maze files (docs/maze-format.md): plain text, one character per square,
// '#' blocked, '.' drivable, 'G' goal, 'S' start area; lines starting with ';'
// are comments; all maze lines have the same length.
#ifndef RONNY_SIM_MAZE_FILE_HPP
#define RONNY_SIM_MAZE_FILE_HPP

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/maze.hpp"
#include "sim/maze_problem.hpp"

namespace ronny::sim {

// The outcome of reading a maze: a maze when the text has the file's shape
// (it may still break the track rules: see checkMaze), else the problems.
struct MazeReadResult {
    std::optional<Maze> maze;
    std::vector<MazeProblem> problems;
};

// The largest maze file read: a competition maze is well under 2 KB.
constexpr std::size_t kMaxMazeFileBytes = 16 * 1024;
// Problems listed for one file; the rest are only counted.
constexpr std::size_t kMaxProblemsShown = 20;

MazeReadResult parseMaze(const std::string &text);
// Refuses files above kMaxMazeFileBytes, directories and unreadable files
// with one problem that says why (the system's reason included).
MazeReadResult readMazeFile(const std::string &path);

// describe() of the first kMaxProblemsShown problems, then a line counting
// the rest.
std::vector<std::string> describeProblems(const std::vector<MazeProblem> &problems,
                                          const std::string &fileName);

// The file text of a maze, with each comment line written as "; comment".
std::string formatMaze(const Maze &maze, const std::vector<std::string> &comments = {});
// Writes formatMaze's text; returns false and sets *error when it cannot.
bool writeMazeFile(const std::string &path, const Maze &maze,
                   const std::vector<std::string> &comments, std::string *error);

} // namespace ronny::sim

#endif
