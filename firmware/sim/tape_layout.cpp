#include "sim/tape_layout.hpp"

#include <algorithm>

namespace ronny::sim {

TapeStrip stripBetween(Square a, Square b)
{
    const double half = kTapeWidthMm / 2.0;
    if (a.row == b.row) { // side by side: a vertical strip
        const double x = std::max(a.col, b.col) * kSquareMm;
        return {x - half, a.row * kSquareMm, x + half, (a.row + 1) * kSquareMm};
    }
    const double y = std::max(a.row, b.row) * kSquareMm;
    return {a.col * kSquareMm, y - half, (a.col + 1) * kSquareMm, y + half};
}

TapeLayout::TapeLayout(const Maze &maze)
{
    const auto start = maze.start();
    const auto entrance = maze.entrance();
    if (start && entrance)
        strips_.push_back(stripBetween(*start, *entrance));
    if (const auto goal = maze.goal())
        for (GridDirection direction : kAllGridDirections) {
            const Square next = neighbour(*goal, direction);
            if (maze.drivable(next) && maze.at(next) != Cell::Start)
                strips_.push_back(stripBetween(*goal, next));
        }
}

bool TapeLayout::near(Point point, double reach) const
{
    // A millimetre more than asked, so rounding in placing a point cannot
    // put it on a strip that this test ruled out.
    const double margin = reach + 1.0;
    return std::any_of(strips_.begin(), strips_.end(), [&](const TapeStrip &s) {
        return point.x >= s.left - margin && point.x <= s.right + margin && point.y >= s.top - margin &&
               point.y <= s.bottom + margin;
    });
}

bool TapeLayout::onTape(Point point) const
{
    return std::any_of(strips_.begin(), strips_.end(), [&](const TapeStrip &s) { return s.contains(point); });
}

} // namespace ronny::sim
