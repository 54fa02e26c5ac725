#include "mission/mission_map.hpp"

#include <deque>

namespace ronny::mission {

bool MissionMap::onMap(Square square) { return square.x >= 0 && square.y >= 0 && square.x < kSize && square.y < kSize; }

MissionMap::Cell MissionMap::at(Square square) const
{
    return onMap(square) ? cells_[static_cast<std::size_t>(square.x)][static_cast<std::size_t>(square.y)] : Cell::Wall;
}

void MissionMap::markDrivable(Square square)
{
    if (!onMap(square))
        return;
    Cell &cell = cells_[static_cast<std::size_t>(square.x)][static_cast<std::size_t>(square.y)];
    if (cell == Cell::Drivable)
        return;
    walls_ -= cell == Cell::Wall ? 1 : 0;
    cell = Cell::Drivable;
    explored_ += square != kStartArea ? 1 : 0;
}

void MissionMap::markWall(Square square)
{
    if (!onMap(square))
        return;
    Cell &cell = cells_[static_cast<std::size_t>(square.x)][static_cast<std::size_t>(square.y)];
    if (cell == Cell::Wall)
        return;
    explored_ -= cell == Cell::Drivable && square != kStartArea ? 1 : 0;
    cell = Cell::Wall;
    ++walls_;
}

std::optional<int> MissionMap::shortestPath(Square from, Square to, bool throughUnknown) const
{
    const auto passable = [&](Square s) {
        const Cell cell = at(s);
        return s == from || s == to || cell == Cell::Drivable || (throughUnknown && cell == Cell::Unknown);
    };
    if (!onMap(from) || !onMap(to))
        return std::nullopt;
    std::array<std::array<int, kSize>, kSize> steps{};
    for (auto &row : steps)
        row.fill(-1);
    std::deque<Square> frontier{from};
    steps[static_cast<std::size_t>(from.x)][static_cast<std::size_t>(from.y)] = 1;
    while (!frontier.empty()) {
        const Square here = frontier.front();
        frontier.pop_front();
        const int count = steps[static_cast<std::size_t>(here.x)][static_cast<std::size_t>(here.y)];
        if (here == to)
            return count;
        for (const Square next : {Square{here.x - 1, here.y}, Square{here.x + 1, here.y}, Square{here.x, here.y - 1},
                                  Square{here.x, here.y + 1}}) {
            if (!onMap(next) || !passable(next))
                continue;
            int &seen = steps[static_cast<std::size_t>(next.x)][static_cast<std::size_t>(next.y)];
            if (seen < 0) {
                seen = count + 1;
                frontier.push_back(next);
            }
        }
    }
    return std::nullopt;
}

std::optional<int> MissionMap::shortestKnownPath(Square from, Square to) const { return shortestPath(from, to, false); }

std::optional<int> MissionMap::shortestPossiblePath(Square from, Square to) const { return shortestPath(from, to, true); }

void MissionMap::clear() { *this = MissionMap(); }

} // namespace ronny::mission
