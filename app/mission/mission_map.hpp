// The robot's map as its messages build it during one mission (0x33
// explored and drivable, 0x34 wall, 0x35 goal), for what the mission report
// counts: squares explored, and whether the rescue drive took a shortest
// path the map knows of.
#ifndef RONNY_MISSION_MISSION_MAP_HPP
#define RONNY_MISSION_MISSION_MAP_HPP

#include <array>
#include <cstdint>
#include <optional>

#include "mission/phase.hpp"

namespace ronny::mission {

class MissionMap {
public:
    static constexpr int kSize = RONNY_MAP_MAX_COORDINATE + 1;
    enum class Cell : uint8_t { Unknown, Drivable, Wall };

    void markDrivable(Square square);
    void markWall(Square square);
    Cell at(Square square) const;
    // Explored drivable squares, the start area not counted.
    int squaresExplored() const { return explored_; }
    int wallsFound() const { return walls_; }

    // Squares on a shortest path from `from` to `to`, both counted, through
    // explored squares only; empty when the map knows no way.
    std::optional<int> shortestKnownPath(Square from, Square to) const;
    // The same through every square not known to be a wall (the robot's
    // optimistic estimate): no path can be shorter than this.
    std::optional<int> shortestPossiblePath(Square from, Square to) const;

    void clear();

private:
    std::optional<int> shortestPath(Square from, Square to, bool throughUnknown) const;
    static bool onMap(Square square);

    std::array<std::array<Cell, kSize>, kSize> cells_{};
    int explored_ = 0;
    int walls_ = 0;
};

} // namespace ronny::mission

#endif
