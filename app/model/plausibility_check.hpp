// Readings no robot can produce. The wire format has no checksum, so a lost
// byte can turn the next bytes into a well-formed frame that says 45056 mm.
// Such frames are suspect: counted and shown in the protocol inspector, but
// kept out of the map, the robot state and the sensor plot. The recording
// keeps every byte regardless.
//
// A frame is suspect when an IR distance is neither a range code
// (below/above) nor within what the sensor measures (ir_sensors.hpp).
// Positions and odometry the robot cannot have driven (a jump, a flood, a
// square outside any maze) are the pose estimate's to refuse
// (pose/pose_estimator.hpp), so that `ronny export --track` refuses the same.
#ifndef RONNY_MODEL_PLAUSIBILITY_CHECK_HPP
#define RONNY_MODEL_PLAUSIBILITY_CHECK_HPP

#include <QString>

#include "protocol/ronny_message.hpp"

namespace ronny::model {

class PlausibilityCheck {
public:
    // Why `message` cannot be physical; empty when it can.
    QString suspectReason(const ronny::Message &message) const;

private:
    QString checkDistances(const std::array<uint16_t, RONNY_IR_COUNT> &mm) const;
};

} // namespace ronny::model

#endif
