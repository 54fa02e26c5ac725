// What one set of IR readings says about the squares around the robot, seen
// from its estimated pose: for each sensor with a usable reading, the square
// whose wall its ray met (the walls of a maze stand on square boundaries,
// docs/maze-format.md) and the squares the ray crossed on the way, which are
// open. The sensors sit where the robot's body carries them
// (sim/robot_geometry.hpp, the 2015 robot's).
//
// Only readings that place a wall without doubt count: within the sensor's
// range and no farther than kSideReachMm (the four side sensors) or
// kFrontReachMm (the front one), meeting a boundary nearly square-on (within
// kMaxIncidenceDeg of its normal), within kBoundaryToleranceMm of it and not
// near a corner; so a pose off by the estimate's error budget still names the
// right square (docs/pose-estimation.md).
#ifndef RONNY_POSE_IR_SIGHTINGS_HPP
#define RONNY_POSE_IR_SIGHTINGS_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "pose/pose.hpp"
#include "protocol/ronny_protocol.h"

namespace ronny::pose {

struct IrSightings {
    std::vector<MapSquare> walls; // each met by one ray
    std::vector<MapSquare> open;  // crossed by a ray (repeats allowed)
};

struct IrRange {
    int minimumMm;
    int maximumMm;
};

constexpr double kSideReachMm = 260.0;
constexpr double kFrontReachMm = 650.0;
constexpr double kMaxIncidenceDeg = 35.0;
constexpr double kBoundaryToleranceMm = 70.0;
constexpr double kCornerMarginMm = 60.0;

// Where one sensor's beam starts and which way it points, in the map frame
// (millimetres; a unit direction): its mount on the robot's body placed at
// `pose`, which must have a heading. The map draws the readings along it.
struct IrRay {
    double faceXMm;
    double faceYMm;
    double dirX;
    double dirY;
};
IrRay irRay(const Pose &pose, int sensor);

// The readings (in the order of 0x40: left rear, left front, right front,
// right rear, front; range codes RONNY_IR_BELOW_RANGE and ..._ABOVE_RANGE
// allowed) seen from `pose`, which must have a heading.
IrSightings sightIrWalls(const Pose &pose, const std::array<uint16_t, RONNY_IR_COUNT> &mm,
                         const std::array<IrRange, RONNY_IR_COUNT> &ranges);

} // namespace ronny::pose

#endif
