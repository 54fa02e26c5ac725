// Breadth-first distances on a maze: the ground truth the mission report
// compares the robot's driving against.
#ifndef RONNY_SIM_MAZE_PATHS_HPP
#define RONNY_SIM_MAZE_PATHS_HPP

#include <vector>

#include "sim/maze.hpp"

namespace ronny::sim {

constexpr int kUnreachable = -1;

// Moves from `from` to every square through drivable squares, row-major
// (index row * cols + col); kUnreachable where no path exists.
std::vector<int> distancesFrom(const Maze &maze, Square from);

// Squares on a shortest path from `from` to `to`, both ends counted
// (1 when they are the same square); kUnreachable when there is no path.
int shortestPathSquares(const Maze &maze, Square from, Square to);

} // namespace ronny::sim

#endif
