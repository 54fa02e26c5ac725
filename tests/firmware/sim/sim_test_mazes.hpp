// Small mazes for the simulator's tests, written inline so each test shows
// the world it runs in.
#ifndef RONNY_TESTS_SIM_TEST_MAZES_HPP
#define RONNY_TESTS_SIM_TEST_MAZES_HPP

#include <stdexcept>
#include <string>

#include "sim/maze_file.hpp"

namespace ronny::sim::test {

inline Maze mazeFromText(const std::string &text)
{
    auto result = parseMaze(text);
    if (!result.maze)
        throw std::invalid_argument("test maze does not parse");
    return *result.maze;
}

// Start area at the bottom, a straight corridor of six squares north.
inline Maze straightCorridor() { return mazeFromText("#G#\n#.#\n#.#\n#.#\n#.#\n#.#\n#S#\n"); }

} // namespace ronny::sim::test

#endif
