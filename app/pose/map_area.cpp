#include "pose/map_area.hpp"

#include <cmath>
#include <cstdlib>

namespace ronny::pose {

MapSquare squareAt(double xMm, double yMm)
{
    // Square centres lie on whole multiples of the side: a square spans half
    // a side either way of its centre.
    return {static_cast<int>(std::floor(xMm / kSquareMm + 0.5)), static_cast<int>(std::floor(yMm / kSquareMm + 0.5))};
}

bool onMap(MapSquare square)
{
    return square.x >= 0 && square.x < kMapSize && square.y >= 0 && square.y < kMapSize;
}

bool inMazeArea(MapSquare square)
{
    // No further south than the start area's row (the grid's edge); east
    // and west either way.
    const int north = kStartSquare.x - square.x;
    const int sideways = std::abs(square.y - kStartSquare.y);
    return north >= kStartSquare.x - kStartArea.x && north <= kMazeReach && sideways <= kMazeReach;
}

} // namespace ronny::pose
