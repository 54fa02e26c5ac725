// The black tape on the floor: a strip across the entrance (between the
// start area and the maze) and one across every open side of the goal.
#ifndef RONNY_SIM_TAPE_LAYOUT_HPP
#define RONNY_SIM_TAPE_LAYOUT_HPP

#include <vector>

#include "sim/maze.hpp"
#include "sim/plane.hpp"

namespace ronny::sim {

// Width of the tape strips (ordinary 25 mm tape), centred on the boundary.
constexpr double kTapeWidthMm = 25.0;

struct TapeStrip {
    double left, top, right, bottom; // mm, axis-aligned
    bool contains(Point p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
};

// A strip on the boundary between two neighbouring squares.
TapeStrip stripBetween(Square a, Square b);

class TapeLayout {
public:
    explicit TapeLayout(const Maze &maze);
    bool onTape(Point point) const;
    // False when no point within `reach` of this one can be on tape (a
    // cheap test before placing a point; true near a strip).
    bool near(Point point, double reach) const;
    const std::vector<TapeStrip> &strips() const { return strips_; }

private:
    std::vector<TapeStrip> strips_;
};

} // namespace ronny::sim

#endif
