// The encoder crossing (docs/bring-up.md fact 3): the robot is moved
// forward along a left curve (pushed by hand, or Forward-left in manual
// mode) and the odometry must report a positive distance and a positive,
// counter-clockwise rotation. A negative rotation with a positive distance
// means the pair is crossed otherwise than the calibration says; a
// negative distance is an encoder's B channel the other way round, a
// harness fault.
#ifndef RONNY_BRINGUP_ENCODER_CROSSING_HPP
#define RONNY_BRINGUP_ENCODER_CROSSING_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// Enough movement to trust the signs.
constexpr int kCrossingMinDistanceMm = 50;
constexpr int kCrossingMinRotationUnits = 15;

// The odometry summed over the movement; the sensor unit's encoders_crossed
// in use while it was made.
StepOutcome encoderCrossingOutcome(int distanceMm, int rotationUnits, int currentEncodersCrossed);

} // namespace ronny::bringup

#endif
