#include "pose/seen_walls.hpp"

#include <limits>

namespace ronny::pose {

namespace {
constexpr std::uint16_t kMaxCount = std::numeric_limits<std::uint16_t>::max();

std::size_t indexOf(MapSquare square) { return static_cast<std::size_t>(square.x * kMapSize + square.y); }

void countUp(std::uint16_t &count)
{
    if (count < kMaxCount) {
        ++count;
    }
}
} // namespace

bool SeenWalls::shows(const Evidence &evidence)
{
    return evidence.met >= kMinSightings && evidence.met > kOpenWeight * evidence.crossed;
}

bool SeenWalls::update(Evidence &evidence)
{
    const bool wall = shows(evidence);
    if (wall == evidence.wall) {
        return false;
    }
    evidence.wall = wall;
    walls_ += wall ? 1 : -1;
    return true;
}

bool SeenWalls::add(const IrSightings &sightings)
{
    bool changed = false;
    for (const MapSquare &square : sightings.open) {
        if (onMap(square)) {
            Evidence &evidence = squares_[indexOf(square)];
            countUp(evidence.crossed);
            changed = update(evidence) || changed;
        }
    }
    for (const MapSquare &square : sightings.walls) {
        if (onMap(square)) {
            Evidence &evidence = squares_[indexOf(square)];
            countUp(evidence.met);
            changed = update(evidence) || changed;
        }
    }
    return changed;
}

bool SeenWalls::isWall(MapSquare square) const { return onMap(square) && squares_[indexOf(square)].wall; }

void SeenWalls::clear()
{
    squares_.fill(Evidence{});
    walls_ = 0;
}

} // namespace ronny::pose
