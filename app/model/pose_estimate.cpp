#include "model/pose_estimate.hpp"

#include <cmath>
#include <QtMath>

#include "model/map_window.hpp"

namespace ronny::model {

QPoint MapPose::square() const
{
    return QPoint(static_cast<int>(std::lround(cell.x())), static_cast<int>(std::lround(cell.y())));
}

double normalisedDegrees(double degrees)
{
    const double wrapped = std::fmod(degrees, 360.0);
    return wrapped < 0 ? wrapped + 360.0 : wrapped;
}

void PoseEstimate::drive(double distanceMm, double rotationDeg)
{
    if (!pose_) {
        pose_ = MapPose{QPointF(MapWindow::kStartCoordinate + 1, MapWindow::kStartCoordinate), 0.0};
    }
    const double midHeading = (pose_->headingDeg + rotationDeg / 2.0) * M_PI / 180.0;
    const double squares = distanceMm / kSquareMm;
    // Heading 0 faces north (decreasing row); 90 faces west (decreasing
    // column): counter-clockwise as seen from above.
    pose_->cell += QPointF(-squares * std::cos(midHeading), -squares * std::sin(midHeading));
    pose_->headingDeg = normalisedDegrees(pose_->headingDeg + rotationDeg);
}

void PoseEstimate::snapTo(QPoint cell, std::optional<double> headingDeg)
{
    const double heading = headingDeg ? normalisedDegrees(*headingDeg) : (pose_ ? pose_->headingDeg : 0.0);
    pose_ = MapPose{QPointF(cell), heading};
}

} // namespace ronny::model
