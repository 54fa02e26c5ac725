// The turn's scale: the robot turns in place N full turns, the person counts
// them on the floor and enters the angle; the odometry's rotation summed
// over the same turns is what the sensor unit counted with its
// rotation_per_tick in use. Two fields follow (docs/bring-up.md, "Rotation"):
// - the sensor unit's rotation_per_tick (1/256 degree per tick), the one in
//   use x true degrees / reported units, rounded once: 0x41 then reports
//   true degrees, so the station's pose and map turn right too;
// - the control unit's rotation_units_per_degree (1/256), the units the new
//   rotation_per_tick reports per true degree: 256 x new x reported /
//   (in use x degrees), rounded once. Nominally 256; it takes up only what
//   the rounding of rotation_per_tick leaves, so the control unit's turns
//   stay exact.
#ifndef RONNY_BRINGUP_ROTATION_SCALE_HPP
#define RONNY_BRINGUP_ROTATION_SCALE_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// At least nearly a full turn, for a ratio good to a fraction of a percent.
constexpr int kMinScaleTurnDegrees = 300;

StepOutcome rotationScaleOutcome(int reportedUnits, int measuredDegrees, int currentRotationPerTick);

} // namespace ronny::bringup

#endif
