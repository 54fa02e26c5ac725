#include "sim/maze_paths.hpp"

#include <deque>

namespace ronny::sim {

std::vector<int> distancesFrom(const Maze &maze, Square from)
{
    auto index = [&](Square s) { return static_cast<size_t>(s.row * maze.cols() + s.col); };
    std::vector<int> distance(static_cast<size_t>(maze.rows() * maze.cols()), kUnreachable);
    if (!maze.drivable(from))
        return distance;
    std::deque<Square> wave{from};
    distance[index(from)] = 0;
    while (!wave.empty()) {
        const Square square = wave.front();
        wave.pop_front();
        for (GridDirection direction : kAllGridDirections) {
            const Square next = neighbour(square, direction);
            if (maze.drivable(next) && distance[index(next)] == kUnreachable) {
                distance[index(next)] = distance[index(square)] + 1;
                wave.push_back(next);
            }
        }
    }
    return distance;
}

int shortestPathSquares(const Maze &maze, Square from, Square to)
{
    if (!maze.contains(to))
        return kUnreachable;
    const int moves = distancesFrom(maze, from)[static_cast<size_t>(to.row * maze.cols() + to.col)];
    return moves == kUnreachable ? kUnreachable : moves + 1;
}

} // namespace ronny::sim
