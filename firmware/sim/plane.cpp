#include "plane.hpp"

#include <algorithm>
#include <limits>

namespace ronny::sim {

double distanceToWalls(const Maze &maze, Point point, double reach)
{
    const Square centre = squareAt(point);
    const int span = static_cast<int>(std::ceil(reach / kSquareMm));
    double best = std::numeric_limits<double>::infinity();
    for (int row = centre.row - span; row <= centre.row + span; ++row)
        for (int col = centre.col - span; col <= centre.col + span; ++col) {
            if (maze.drivable({row, col}))
                continue;
            // Closest point of the blocked square to the point.
            const double x0 = col * kSquareMm, y0 = row * kSquareMm;
            const double cx = std::clamp(point.x, x0, x0 + kSquareMm);
            const double cy = std::clamp(point.y, y0, y0 + kSquareMm);
            best = std::min(best, std::hypot(point.x - cx, point.y - cy));
        }
    return best;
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
