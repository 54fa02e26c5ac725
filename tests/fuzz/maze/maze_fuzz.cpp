// libFuzzer target for the maze reader and checker: any text gives a maze or
// problems, each with a location inside the text, and a maze read is checked
// without crashing; the listing of problems stays capped.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "sim/maze_check.hpp"
#include "sim/maze_file.hpp"

using namespace ronny::sim;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    if (size > kMaxMazeFileBytes)
        return 0; // the file reader refuses these before parsing
    const std::string text(reinterpret_cast<const char *>(data), size);
    const MazeReadResult read = parseMaze(text);
    if (!read.maze && read.problems.empty())
        std::abort();
    for (const MazeProblem &problem : read.problems) {
        if (problem.line < 0 || static_cast<std::size_t>(problem.line) > size + 1 || problem.column < 0)
            std::abort();
    }
    if (read.maze) {
        const std::vector<MazeProblem> problems = checkMaze(*read.maze);
        if (describeProblems(problems, "fuzz").size() > kMaxProblemsShown + 1)
            std::abort();
        const MazeReadResult again = parseMaze(formatMaze(*read.maze));
        if (!again.maze || again.maze->rows() != read.maze->rows())
            std::abort();
    }
    return 0;
}
