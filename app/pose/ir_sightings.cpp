#include "pose/ir_sightings.hpp"

#include <algorithm>
#include <cmath>

#include "pose/map_area.hpp"
#include "sim/robot_geometry.hpp"

namespace ronny::pose {

namespace {

constexpr double kHalfSquareMm = kSquareMm / 2.0;
// The stretch of a ray short of its end that is taken as open, and how far
// inside a square a point of it must lie to say so.
constexpr double kOpenShortOfHitMm = 80.0;
constexpr double kOpenStepMm = 40.0;
constexpr double kOpenInsideMm = 30.0;

struct Vec {
    double x;
    double y;
};

Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator*(double k, Vec v) { return {k * v.x, k * v.y}; }

// The square boundary nearest to a coordinate: boundaries lie half a square
// from the centres, which are whole multiples of a side.
double nearestBoundary(double coordinate)
{
    return std::round((coordinate - kHalfSquareMm) / kSquareMm) * kSquareMm + kHalfSquareMm;
}

int squareIndex(double coordinate) { return static_cast<int>(std::lround(coordinate / kSquareMm)); }

// The square beyond the boundary at `boundary` for a ray going `direction`
// along that axis.
int squareBeyond(double boundary, double direction)
{
    return squareIndex(boundary + (direction > 0 ? kHalfSquareMm : -kHalfSquareMm));
}

// The wall square a ray's end names, if it names one without doubt.
bool wallAt(Vec hit, Vec direction, MapSquare &wall)
{
    const double squareOn = std::cos(kMaxIncidenceDeg * sim::kPi / 180.0);
    const double boundaryX = nearestBoundary(hit.x);
    const double boundaryY = nearestBoundary(hit.y);
    const bool clearOfCornerX = std::abs(hit.y - boundaryY) >= kCornerMarginMm;
    const bool clearOfCornerY = std::abs(hit.x - boundaryX) >= kCornerMarginMm;
    if (std::abs(direction.x) >= squareOn && std::abs(hit.x - boundaryX) <= kBoundaryToleranceMm && clearOfCornerX) {
        wall = {squareBeyond(boundaryX, direction.x), squareIndex(hit.y)};
        return true;
    }
    if (std::abs(direction.y) >= squareOn && std::abs(hit.y - boundaryY) <= kBoundaryToleranceMm && clearOfCornerY) {
        wall = {squareIndex(hit.x), squareBeyond(boundaryY, direction.y)};
        return true;
    }
    return false;
}

// The squares a ray from `face` crosses over `length`, where a point of it
// lies well inside one.
void addOpen(Vec face, Vec direction, double length, std::vector<MapSquare> &open)
{
    for (double along = 0; along <= length; along += kOpenStepMm) {
        const Vec point = face + along * direction;
        const bool insideX = std::abs(point.x - nearestBoundary(point.x)) >= kOpenInsideMm;
        const bool insideY = std::abs(point.y - nearestBoundary(point.y)) >= kOpenInsideMm;
        if (insideX && insideY) {
            open.push_back(squareAt(point.x, point.y));
        }
    }
}

} // namespace

IrRay irRay(const Pose &pose, int sensor)
{
    const double heading = pose.headingDeg.value_or(0.0) * sim::kPi / 180.0;
    // The robot's forward and left in the map frame (x south, y east;
    // heading 0 faces north, 90 west).
    const Vec forward{-std::cos(heading), -std::sin(heading)};
    const Vec left{std::sin(heading), -std::cos(heading)};
    const sim::SensorMount &mount = sim::kIrMounts[static_cast<std::size_t>(sensor)];
    const Vec face = Vec{pose.xMm, pose.yMm} + mount.forwardMm * forward + mount.leftMm * left;
    const Vec direction = std::cos(mount.angle) * forward + std::sin(mount.angle) * left;
    return {face.x, face.y, direction.x, direction.y};
}

IrSightings sightIrWalls(const Pose &pose, const std::array<uint16_t, RONNY_IR_COUNT> &mm,
                         const std::array<IrRange, RONNY_IR_COUNT> &ranges)
{
    IrSightings sightings;
    if (!pose.headingDeg) {
        return sightings;
    }
    sightings.open.push_back(pose.square());
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const IrRay ray = irRay(pose, sensor);
        const Vec face{ray.faceXMm, ray.faceYMm};
        const Vec direction{ray.dirX, ray.dirY};
        const double reach = sensor == RONNY_IR_FRONT ? kFrontReachMm : kSideReachMm;
        const uint16_t value = mm[static_cast<std::size_t>(sensor)];
        const IrRange &range = ranges[static_cast<std::size_t>(sensor)];
        if (value == RONNY_IR_ABOVE_RANGE) {
            addOpen(face, direction, std::min<double>(reach, range.maximumMm) - kOpenShortOfHitMm, sightings.open);
            continue;
        }
        if (value == RONNY_IR_BELOW_RANGE || value < range.minimumMm || value > range.maximumMm || value > reach) {
            continue;
        }
        const Vec hit = face + static_cast<double>(value) * direction;
        MapSquare wall;
        if (wallAt(hit, direction, wall)) {
            sightings.walls.push_back(wall);
        }
        addOpen(face, direction, value - kOpenShortOfHitMm, sightings.open);
    }
    return sightings;
}

} // namespace ronny::pose
