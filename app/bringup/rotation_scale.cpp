#include "bringup/rotation_scale.hpp"

#include <cstdlib>

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

StepOutcome rotationScaleOutcome(int reportedUnits, int measuredDegrees)
{
    const int units = std::abs(reportedUnits);
    if (measuredDegrees < kMinScaleTurnDegrees)
        return StepOutcome::fail("enter the angle turned in degrees (360 for each full turn), at least " +
                                 std::to_string(kMinScaleTurnDegrees));
    if (units < kMinScaleTurnDegrees / 2)
        return StepOutcome::fail("the odometry reports " + std::to_string(units) +
                                 " rotation units: turn in place at least one full turn");
    const auto value = static_cast<int>(roundedRatio(int64_t{256} * units, measuredDegrees));
    const FieldRef field{CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE};
    const std::string figures = std::to_string(measuredDegrees) + " degrees turned, " + std::to_string(units) +
                                " units reported: rotation_units_per_degree " + std::to_string(value);
    return fieldOutcome(field, value, figures, "count the turns again");
}

} // namespace ronny::bringup
