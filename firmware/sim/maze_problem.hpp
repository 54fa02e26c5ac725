// One problem found in a maze file, located by line and column (1-based,
// counted in the file as written, comment lines included).
#ifndef RONNY_SIM_MAZE_PROBLEM_HPP
#define RONNY_SIM_MAZE_PROBLEM_HPP

#include <string>

namespace ronny::sim {

struct MazeProblem {
    int line = 0;   // 0 when the problem concerns the whole file
    int column = 0; // 0 when the problem concerns a whole line
    std::string message;
};

// "FILE:3:7: two start areas" style text ("FILE: ..." without a location).
std::string describe(const MazeProblem &problem, const std::string &fileName);

} // namespace ronny::sim

#endif
