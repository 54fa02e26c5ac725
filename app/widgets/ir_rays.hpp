// The five IR readings as the map draws them: a ray from each sensor's face
// on the robot, in the direction it looks, as long as the reading, in the
// map's own scale (a square is 400 mm), so the map alone shows what the
// robot sees. A reading above the sensor's range is drawn to the end of the
// range and marked open (nothing within it); below the range, to its start
// and marked too close. The sensors sit where the robot's body carries them
// (sim/robot_geometry.hpp: the 2015 robot's, which the simulator uses too).
#ifndef RONNY_WIDGETS_IR_RAYS_HPP
#define RONNY_WIDGETS_IR_RAYS_HPP

#include <QPointF>
#include <array>

#include "model/ir_sensors.hpp"
#include "model/pose_estimate.hpp"
#include "model/robot_state.hpp"

namespace ronny::widgets {

struct IrRay {
    // In map squares as MapPose counts them: (row, column), whole numbers
    // at square centres.
    QPointF from; // the sensor's face
    QPointF to;   // the reading's end (the wall seen, or the range's end)
    model::IrReading reading = model::IrReading::InRange;
};

std::array<IrRay, RONNY_IR_COUNT> irRays(const model::MapPose &pose, const model::RobotState::Distances &distances);

} // namespace ronny::widgets

#endif
