// Where the robot is between position messages: the station integrates the
// odometry (0x41: distance and rotation since the last message) from the last
// reported square, so the marker moves and turns in manual mode, where the
// control unit reports no position at all. A position message snaps the
// estimate back to the reported square's centre.
#ifndef RONNY_MODEL_POSE_ESTIMATE_HPP
#define RONNY_MODEL_POSE_ESTIMATE_HPP

#include <QPoint>
#include <QPointF>
#include <optional>

namespace ronny::model {

// A pose in map units: `cell` is (row, column) in squares as QPoint holds a
// map cell (x the row, north decreasing it; y the column, east increasing
// it), with whole numbers at square centres. The heading is in degrees
// counter-clockwise from north, as the odometry's rotation counts, in
// [0, 360).
struct MapPose {
    QPointF cell;
    double headingDeg = 0.0;
    // The square the pose lies in.
    QPoint square() const;
};

class PoseEstimate {
public:
    // A maze square's side (docs/maze-format.md).
    static constexpr double kSquareMm = 400.0;

    // Empty until the first position or odometry message.
    std::optional<MapPose> pose() const { return pose_; }

    // Odometry: moves `distanceMm` along the heading halfway through the
    // turn (the robot turns while it drives), turning by `rotationDeg`. Before
    // any position the robot is where every run begins: in the start area,
    // the square south of the start square, facing north.
    void drive(double distanceMm, double rotationDeg);
    // A position message: the robot is at the square's centre. The heading
    // is kept unless given (a robot whose odometry has no rotation).
    void snapTo(QPoint cell, std::optional<double> headingDeg);
    void clear() { pose_.reset(); }

private:
    std::optional<MapPose> pose_;
};

// Degrees wrapped into [0, 360).
double normalisedDegrees(double degrees);

} // namespace ronny::model

#endif
