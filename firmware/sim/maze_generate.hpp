// Random mazes that pass checkMaze: a tree of corridors grown from the
// entrance on a lattice of squares two apart (mostly depth first, so it has
// long corridors, turns, junctions and dead ends), covering a share of the
// lattice, then extra openings for loops; the start area below the bottom
// row and the goal at a random square of the tree.
#ifndef RONNY_SIM_MAZE_GENERATE_HPP
#define RONNY_SIM_MAZE_GENERATE_HPP

#include <cstdint>
#include <string>

#include "sim/maze.hpp"

namespace ronny::sim {

struct MazeGenerateOptions {
    uint64_t seed = 1;
    int size = 15;  // the drivable box is size x size squares; odd, 3..15
    int loops = 0;  // extra openings, each closing a loop (fewer when the maze has no more room)
    // Share of the lattice's rooms the corridors reach, (0, 1]. The default
    // leaves about half the box blocked, like a competition track that a
    // robot can map and rescue in the five minutes; 1 fills the whole box.
    double fill = 0.5;
};

// Throws std::invalid_argument for a size that is even or outside 3..15,
// negative loops or a fill outside (0, 1].
Maze generateMaze(const MazeGenerateOptions &options);

} // namespace ronny::sim

#endif
