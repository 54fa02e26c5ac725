#include "pose/pose.hpp"

#include <cmath>

#include "pose/map_area.hpp"

namespace ronny::pose {

const char *poseSourceName(PoseSource source)
{
    switch (source) {
    case PoseSource::Position: return "position";
    case PoseSource::Odometry: return "odometry";
    case PoseSource::StartArea: return "start area";
    case PoseSource::Unknown: return "unknown";
    }
    return "?";
}

MapSquare Pose::square() const { return squareAt(xMm, yMm); }

double normalisedDegrees(double degrees)
{
    const double wrapped = std::fmod(degrees, 360.0);
    const double positive = wrapped < 0 ? wrapped + 360.0 : wrapped;
    // fmod of a tiny negative number plus 360 rounds to 360 itself.
    return positive >= 360.0 ? 0.0 : positive;
}

double degreesBetween(double from, double to)
{
    const double turn = normalisedDegrees(to - from);
    return turn > 180.0 ? turn - 360.0 : turn;
}

} // namespace ronny::pose
