// Plane geometry of the world: millimetres on the maze grid, x along the
// columns (east), y along the rows (south, the file's "down"). A heading of 0
// faces east, pi/2 faces south (angles grow clockwise as drawn).
#ifndef RONNY_SIM_PLANE_HPP
#define RONNY_SIM_PLANE_HPP

#include <cmath>
#include <cstring>

#include "sim/maze.hpp"

namespace ronny::sim {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

struct Pose {
    Point position;
    double heading = 0.0;
};

// A heading with its cosine and sine, for placing many points with one
// heading at the cost of one sincos.
struct HeadingTrig {
    double angle = 0.0;
    double cos = 1.0;
    double sin = 0.0;
    static HeadingTrig of(double angle) { return {angle, std::cos(angle), std::sin(angle)}; }
    // The same angle to the last bit (so -0.0 is not +0.0): same cos and sin.
    bool holds(double other) const { return std::memcmp(&angle, &other, sizeof angle) == 0; }
};

// A point given in the robot's frame (forward, left) in world coordinates.
inline Point robotPoint(Point position, const HeadingTrig &heading, double forwardMm, double leftMm)
{
    const double c = heading.cos, s = heading.sin;
    return {position.x + forwardMm * c + leftMm * s, position.y + forwardMm * s - leftMm * c};
}

inline Point robotPoint(const Pose &pose, double forwardMm, double leftMm)
{
    return robotPoint(pose.position, HeadingTrig::of(pose.heading), forwardMm, leftMm);
}

// The square a point lies in (points on a boundary belong to the square east / south of it).
inline Square squareAt(Point point)
{
    return {static_cast<int>(std::floor(point.y / kSquareMm)), static_cast<int>(std::floor(point.x / kSquareMm))};
}

inline Point squareCentre(Square square)
{
    return {(square.col + 0.5) * kSquareMm, (square.row + 0.5) * kSquareMm};
}

// The heading that faces a grid direction.
inline double headingOf(GridDirection direction)
{
    switch (direction) {
    case GridDirection::East: return 0.0;
    case GridDirection::South: return M_PI / 2;
    case GridDirection::West: return M_PI;
    case GridDirection::North: return -M_PI / 2;
    }
    return 0.0;
}

// Shortest distance from a point to the blocked squares near it (the maze's
// walls), exact when it is below `reach`; a value of `reach` or more means
// "nothing within reach".
double distanceToWalls(const Maze &maze, Point point, double reach);

// Distance along a ray to the first wall, at most maxMm.
double castRay(const Maze &maze, Point origin, double angle, double maxMm);

} // namespace ronny::sim

#endif
