#include "sim/maze_check.hpp"

#include <algorithm>
#include <string>

#include "sim/maze_paths.hpp"

namespace ronny::sim {

namespace {

MazeProblem at(const Maze &maze, Square square, std::string message)
{
    return {maze.sourceLine(square.row), square.col + 1, std::move(message)};
}

void checkSingle(const Maze &maze, Cell cell, const char *what, std::vector<MazeProblem> &problems)
{
    const std::vector<Square> found = maze.squaresOf(cell);
    if (found.empty())
        problems.push_back({0, 0, std::string("no ") + what + " ('" + static_cast<char>(cell) + "')"});
    for (size_t i = 1; i < found.size(); ++i)
        problems.push_back(at(maze, found[i], std::string("a second ") + what + " (only one allowed)"));
}

bool onGridEdge(const Maze &maze, Square square)
{
    return square.row == 0 || square.col == 0 || square.row == maze.rows() - 1 ||
           square.col == maze.cols() - 1;
}

void checkStartArea(const Maze &maze, std::vector<MazeProblem> &problems)
{
    for (Square start : maze.squaresOf(Cell::Start)) {
        if (!onGridEdge(maze, start))
            problems.push_back(at(maze, start, "the start area must lie on the edge of the grid"));
        int open = 0;
        for (GridDirection direction : kAllGridDirections)
            open += maze.drivable(neighbour(start, direction)) ? 1 : 0;
        if (open != 1)
            problems.push_back(at(maze, start,
                                  "the start area must touch exactly one drivable square (the "
                                  "entrance), it touches " +
                                      std::to_string(open)));
    }
}

void checkBox(const Maze &maze, std::vector<MazeProblem> &problems)
{
    int top = maze.rows(), bottom = -1, left = maze.cols(), right = -1;
    for (Square square : maze.drivableSquares()) {
        if (maze.at(square) == Cell::Start)
            continue;
        top = std::min(top, square.row);
        bottom = std::max(bottom, square.row);
        left = std::min(left, square.col);
        right = std::max(right, square.col);
    }
    if (bottom < 0) {
        problems.push_back({0, 0, "no drivable squares besides the start area"});
        return;
    }
    const int height = bottom - top + 1;
    const int width = right - left + 1;
    if (height > kMaxMazeSquares || width > kMaxMazeSquares)
        problems.push_back({maze.sourceLine(top), left + 1,
                            "the drivable squares span " + std::to_string(width) + " x " +
                                std::to_string(height) + " squares, more than " +
                                std::to_string(kMaxMazeSquares) + " x " +
                                std::to_string(kMaxMazeSquares)});
}

void checkReachable(const Maze &maze, std::vector<MazeProblem> &problems)
{
    const std::vector<Square> starts = maze.squaresOf(Cell::Start);
    if (starts.empty())
        return; // already reported
    const std::vector<int> distance = distancesFrom(maze, starts.front());
    for (Square square : maze.drivableSquares())
        if (distance[static_cast<size_t>(square.row * maze.cols() + square.col)] == kUnreachable)
            problems.push_back(at(maze, square, "drivable square not reachable from the start area"));
}

void checkCorridorWidth(const Maze &maze, std::vector<MazeProblem> &problems)
{
    for (int row = 0; row + 1 < maze.rows(); ++row)
        for (int col = 0; col + 1 < maze.cols(); ++col)
            if (maze.drivable({row, col}) && maze.drivable({row, col + 1}) &&
                maze.drivable({row + 1, col}) && maze.drivable({row + 1, col + 1}))
                problems.push_back(at(maze, {row, col},
                                      "2 x 2 block of drivable squares (corridors are one square "
                                      "wide)"));
}

} // namespace

std::vector<MazeProblem> checkMaze(const Maze &maze)
{
    std::vector<MazeProblem> problems;
    checkSingle(maze, Cell::Start, "start area", problems);
    checkSingle(maze, Cell::Goal, "goal", problems);
    checkStartArea(maze, problems);
    checkBox(maze, problems);
    checkReachable(maze, problems);
    checkCorridorWidth(maze, problems);
    return problems;
}

} // namespace ronny::sim
