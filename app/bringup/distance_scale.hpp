// Distance per tick (the sensor unit's distance_per_tick, 1/256 mm): the
// robot drives a straight line in manual mode, the person measures it with
// a tape measure, and the odometry's sum over the same drive is what the
// robot believed. The new value is the one in use times measured /
// reported, rounded once (docs/bring-up.md, "Distance").
#ifndef RONNY_BRINGUP_DISTANCE_SCALE_HPP
#define RONNY_BRINGUP_DISTANCE_SCALE_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// A drive shorter than this gives too coarse a ratio (the odometry counts
// whole mm per relay).
constexpr int kMinScaleDriveMm = 300;

StepOutcome distanceScaleOutcome(int reportedMm, int measuredMm, int currentDistancePerTick);

} // namespace ronny::bringup

#endif
