#include "widgets/ir_rays.hpp"

#include <cmath>

#include "sim/robot_geometry.hpp"

namespace ronny::widgets {

std::array<IrRay, RONNY_IR_COUNT> irRays(const model::MapPose &pose, const model::RobotState::Distances &distances)
{
    const double heading = pose.headingDeg * sim::kPi / 180.0;
    // The robot's forward and left in (row, column): heading 0 faces north
    // (rows decrease), 90 faces west (columns decrease).
    const QPointF forward(-std::cos(heading), -std::sin(heading));
    const QPointF left(std::sin(heading), -std::cos(heading));
    constexpr double kSquareMm = model::PoseEstimate::kSquareMm;
    std::array<IrRay, RONNY_IR_COUNT> rays;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const sim::SensorMount &mount = sim::kIrMounts[sensor];
        const model::IrSensorInfo &info = model::irSensorInfo(sensor);
        const QPointF face = pose.cell + (mount.forwardMm * forward + mount.leftMm * left) / kSquareMm;
        const QPointF looking = std::cos(mount.angle) * forward + std::sin(mount.angle) * left;
        const uint16_t value = distances[static_cast<std::size_t>(sensor)];
        IrRay &ray = rays[static_cast<std::size_t>(sensor)];
        ray.reading = model::classifyIrReading(value);
        double lengthMm = value;
        if (ray.reading == model::IrReading::BelowRange) {
            lengthMm = info.minimumMm;
        } else if (ray.reading == model::IrReading::AboveRange) {
            lengthMm = info.maximumMm;
        }
        ray.from = face;
        ray.to = face + looking * (lengthMm / kSquareMm);
    }
    return rays;
}

} // namespace ronny::widgets
