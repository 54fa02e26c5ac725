#include "bringup/distance_scale.hpp"

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

StepOutcome distanceScaleOutcome(int reportedMm, int measuredMm, int currentDistancePerTick)
{
    if (reportedMm < kMinScaleDriveMm)
        return StepOutcome::fail("the odometry reports " + std::to_string(reportedMm) +
                                 " mm: drive forward at least " + std::to_string(kMinScaleDriveMm) + " mm");
    if (measuredMm < kMinScaleDriveMm)
        return StepOutcome::fail("enter the distance the tape measure shows, at least " +
                                 std::to_string(kMinScaleDriveMm) + " mm");
    const auto value = static_cast<int>(roundedRatio(int64_t{currentDistancePerTick} * measuredMm, reportedMm));
    const FieldRef field{CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK};
    const std::string figures = std::to_string(measuredMm) + " mm measured, " + std::to_string(reportedMm) +
                                " mm reported: distance_per_tick " + std::to_string(value);
    return fieldOutcome(field, value, figures, "measure again");
}

} // namespace ronny::bringup
