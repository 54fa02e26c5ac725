// Checks a maze against the 2015 track specification (2015 system section
// 10.1) as
// docs/maze-format.md states it.
#ifndef RONNY_SIM_MAZE_CHECK_HPP
#define RONNY_SIM_MAZE_CHECK_HPP

#include <vector>

#include "sim/maze.hpp"
#include "sim/maze_problem.hpp"

namespace ronny::sim {

// The largest box (in squares) the drivable squares other than S must fit in:
// the maze fits in 6 x 6 m.
constexpr int kMaxMazeSquares = 15;

// Every rule the maze breaks, located in its source file; empty when valid.
std::vector<MazeProblem> checkMaze(const Maze &maze);

} // namespace ronny::sim

#endif
