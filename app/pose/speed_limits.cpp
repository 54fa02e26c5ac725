#include "pose/speed_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pose/map_area.hpp"
#include "sim/robot_geometry.hpp"

namespace ronny::pose {

namespace {
constexpr double kMargin = 1.25;
} // namespace

const double OdometryBudget::kDistanceMmPerS = sim::kTopSpeedMmPerS * kMargin;
// Wheels at top speed against each other turn the robot by 2 v / track
// radians a second.
const double OdometryBudget::kRotationDegPerS =
    2.0 * sim::kTopSpeedMmPerS / sim::kWheelTrackMm * 180.0 / sim::kPi * kMargin;
const double kMaxSquaresPerS = sim::kTopSpeedMmPerS / kSquareMm + 0.5;

void OdometryBudget::refill(double timeS)
{
    if (!lastS_) {
        distanceMm_ = kDistanceMmPerS * kBurstS;
        rotationDeg_ = kRotationDegPerS * kBurstS;
    } else {
        const double elapsed = std::max(0.0, timeS - *lastS_);
        distanceMm_ = std::min(kDistanceMmPerS * kBurstS, distanceMm_ + elapsed * kDistanceMmPerS);
        rotationDeg_ = std::min(kRotationDegPerS * kBurstS, rotationDeg_ + elapsed * kRotationDegPerS);
    }
    // Time never runs backwards for the budget (a recording's times only
    // grow, but a caller's may not).
    lastS_ = lastS_ ? std::max(*lastS_, timeS) : timeS;
}

bool OdometryBudget::spend(double distanceMm, double rotationDeg, double timeS)
{
    refill(timeS);
    const double distance = std::abs(distanceMm);
    const double rotation = std::abs(rotationDeg);
    if (distance > distanceMm_ || rotation > rotationDeg_) {
        return false;
    }
    distanceMm_ -= distance;
    rotationDeg_ -= rotation;
    return true;
}

bool positionReachable(const std::optional<MapSquare> &from, double fromS, MapSquare to, double toS, int &squares)
{
    if (!from) {
        squares = 0;
        return true;
    }
    squares = std::max(std::abs(to.x - from->x), std::abs(to.y - from->y));
    const double reachable = 1 + std::ceil(std::max(0.0, toS - fromS) * kMaxSquaresPerS);
    return squares <= reachable;
}

} // namespace ronny::pose
