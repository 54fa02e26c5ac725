#include "sim/plane.hpp"

#include <algorithm>
#include <limits>

namespace ronny::sim {

namespace {

// The nearest blocked square of rows first.row..last.row and columns
// first.col..last.col, if nearer than sqrt(reachSquared). The squared
// distance rules a square out cheaply; one that may lie within reach gets
// the same hypot as always, so a distance below reach is exactly what a
// search of every square would give.
double nearestBlocked(const Maze &maze, Point point, double reachSquared, Square first, Square last)
{
    double best = std::numeric_limits<double>::infinity();
    for (int row = first.row; row <= last.row; ++row) {
        const double y0 = row * kSquareMm;
        const double dy = point.y - std::clamp(point.y, y0, y0 + kSquareMm);
        for (int col = first.col; col <= last.col; ++col) {
            const double x0 = col * kSquareMm;
            const double dx = point.x - std::clamp(point.x, x0, x0 + kSquareMm);
            if (dx * dx + dy * dy > reachSquared || maze.drivable({row, col}))
                continue;
            best = std::min(best, std::hypot(dx, dy));
        }
    }
    return best;
}

} // namespace

double distanceToWalls(const Maze &maze, Point point, double reach)
{
    // Only squares whose box comes within reach matter (the world asks at
    // every step, and the mission stream depends on the answer to the last
    // bit). A millimetre of margin, so rounding can only add squares.
    const double reachSquared = reach * reach * (1.0 + 1e-9);
    const double around = reach + 1.0;
    if (around >= kSquareMm / 2) {
        const Square first = squareAt({point.x - around, point.y - around});
        const Square last = squareAt({point.x + around, point.y + around});
        return nearestBlocked(maze, point, reachSquared, first, last);
    }
    // Within half a square: the point's own square and those across the
    // sides it is near (mostly none).
    const Square own = squareAt(point);
    const double left = own.col * kSquareMm, top = own.row * kSquareMm;
    const Square first{point.y - top > around ? own.row : own.row - 1,
                       point.x - left > around ? own.col : own.col - 1};
    const Square last{top + kSquareMm - point.y > around ? own.row : own.row + 1,
                      left + kSquareMm - point.x > around ? own.col : own.col + 1};
    if (first == own && last == own && maze.drivable(own))
        return std::numeric_limits<double>::infinity();
    return nearestBlocked(maze, point, reachSquared, first, last);
}

double castRay(const Maze &maze, Point origin, double angle, double maxMm)
{
    // Grid traversal (Amanatides-Woo): step from square boundary to boundary.
    const double dx = std::cos(angle), dy = std::sin(angle);
    Square square = squareAt(origin);
    if (!maze.drivable(square))
        return 0.0;
    const int stepCol = dx > 0 ? 1 : -1;
    const int stepRow = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double nextX = (square.col + (dx > 0 ? 1 : 0)) * kSquareMm;
    const double nextY = (square.row + (dy > 0 ? 1 : 0)) * kSquareMm;
    double tMaxX = std::abs(dx) < 1e-12 ? inf : (nextX - origin.x) / dx;
    double tMaxY = std::abs(dy) < 1e-12 ? inf : (nextY - origin.y) / dy;
    const double tDeltaX = std::abs(dx) < 1e-12 ? inf : kSquareMm / std::abs(dx);
    const double tDeltaY = std::abs(dy) < 1e-12 ? inf : kSquareMm / std::abs(dy);
    while (true) {
        double t;
        if (tMaxX < tMaxY) {
            t = tMaxX;
            tMaxX += tDeltaX;
            square.col += stepCol;
        } else {
            t = tMaxY;
            tMaxY += tDeltaY;
            square.row += stepRow;
        }
        if (t >= maxMm)
            return maxMm;
        if (!maze.drivable(square))
            return std::max(0.0, t);
    }
}

} // namespace ronny::sim
