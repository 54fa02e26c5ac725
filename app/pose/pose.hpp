// The robot's pose as the station estimates it, and where each part of it
// came from. One frame for everything the station draws or exports: the
// robot's map (the control unit's 33 x 33 matrix, docs/maze-format.md) in
// millimetres, x along the rows (north decreases it), y along the columns
// (east increases it), the centre of map square (x, y) at (400 x, 400 y);
// the heading in degrees counter-clockwise from the map's north, as the
// odometry's rotation counts, in [0, 360). sim::MapPose is the same frame for
// the simulator's true pose.
#ifndef RONNY_POSE_POSE_HPP
#define RONNY_POSE_POSE_HPP

#include <optional>

namespace ronny::pose {

// Where a part of the pose came from.
enum class PoseSource {
    Position,  // a 0x30 position: the centre of the reported square
    Odometry,  // dead reckoning from 0x41 odometry since the last anchor
    StartArea, // assumed: where every run begins (the start area, facing north)
    Unknown    // nothing the robot sent says (the 2015 odometry has no rotation)
};

// "position", "odometry", "start area", "unknown": the CSV's words.
const char *poseSourceName(PoseSource source);

// A square of the robot's map: x the row, y the column (as 0x30 sends them).
struct MapSquare {
    int x = 0;
    int y = 0;
    bool operator==(const MapSquare &other) const { return x == other.x && y == other.y; }
    bool operator!=(const MapSquare &other) const { return !(*this == other); }
};

struct Pose {
    double xMm = 0.0;
    double yMm = 0.0;
    std::optional<double> headingDeg; // empty when unknown
    PoseSource positionSource = PoseSource::Unknown;
    PoseSource headingSource = PoseSource::Unknown;
    double timeS = 0.0; // session time of the message that made this pose

    // The square the position lies in.
    MapSquare square() const;
};

// Degrees wrapped into [0, 360).
double normalisedDegrees(double degrees);
// The smallest turn from `from` to `to`, in (-180, 180].
double degreesBetween(double from, double to);

} // namespace ronny::pose

#endif
