// Rotation units per degree (the control unit's rotation_units_per_degree,
// 1/256): the robot turns in place N full turns, the person counts them on
// the floor and enters the angle; the odometry's rotation summed over the
// same turns is what the sensor unit counted. The value is 256 x reported
// units / true degrees, rounded once; the sensor unit's count does not
// depend on it, so the one in use does not enter (docs/bring-up.md,
// "Rotation").
#ifndef RONNY_BRINGUP_ROTATION_SCALE_HPP
#define RONNY_BRINGUP_ROTATION_SCALE_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// At least nearly a full turn, for a ratio good to a fraction of a percent.
constexpr int kMinScaleTurnDegrees = 300;

StepOutcome rotationScaleOutcome(int reportedUnits, int measuredDegrees);

} // namespace ronny::bringup

#endif
