// The walls the station has seen with the IR sensors (in manual mode, where
// the robot maps nothing itself), as evidence per square of the 33 x 33 map:
// rays that ended on its wall and rays that crossed it. A square is shown as
// a wall once kMinSightings rays met it and they outnumber those that crossed
// it kOpenWeight times over: a single stray reading, or a wall placed by a
// pose that was off, does not make a wall.
#ifndef RONNY_POSE_SEEN_WALLS_HPP
#define RONNY_POSE_SEEN_WALLS_HPP

#include <array>
#include <cstdint>

#include "pose/ir_sightings.hpp"
#include "pose/map_area.hpp"

namespace ronny::pose {

class SeenWalls {
public:
    static constexpr int kMinSightings = 3;
    static constexpr int kOpenWeight = 4;

    // Adds the evidence; returns whether a square became, or stopped being,
    // a seen wall.
    bool add(const IrSightings &sightings);
    bool isWall(MapSquare square) const;
    // How many squares are seen walls.
    int count() const { return walls_; }
    void clear();

private:
    struct Evidence {
        std::uint16_t met = 0;
        std::uint16_t crossed = 0;
        bool wall = false;
    };
    static bool shows(const Evidence &evidence);
    bool update(Evidence &evidence);

    std::array<Evidence, kMapSize * kMapSize> squares_{};
    int walls_ = 0;
};

} // namespace ronny::pose

#endif
