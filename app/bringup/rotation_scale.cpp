#include "bringup/rotation_scale.hpp"

#include <cstdlib>

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

StepOutcome rotationScaleOutcome(int reportedUnits, int measuredDegrees, int currentRotationPerTick)
{
    const int units = std::abs(reportedUnits);
    if (measuredDegrees < kMinScaleTurnDegrees)
        return StepOutcome::fail("enter the angle turned in degrees (360 for each full turn), at least " +
                                 std::to_string(kMinScaleTurnDegrees));
    if (units < kMinScaleTurnDegrees / 2)
        return StepOutcome::fail("the odometry reports " + std::to_string(units) +
                                 " rotation units: turn in place at least one full turn");
    const auto perTick =
        static_cast<int>(roundedRatio(int64_t{currentRotationPerTick} * measuredDegrees, units));
    const FieldRef perTickField{CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK};
    const std::string figures = std::to_string(measuredDegrees) + " degrees turned, " + std::to_string(units) +
                                " units reported: rotation_per_tick " + std::to_string(perTick);
    const StepOutcome sensor = fieldOutcome(perTickField, perTick, figures, "count the turns again");
    if (!sensor.passed)
        return sensor;
    const auto unitsPerDegree = static_cast<int>(
        roundedRatio(int64_t{256} * perTick * units, int64_t{currentRotationPerTick} * measuredDegrees));
    const FieldRef unitsField{CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE};
    StepOutcome both = fieldOutcome(unitsField, unitsPerDegree,
                                    figures + ", rotation_units_per_degree " + std::to_string(unitsPerDegree),
                                    "count the turns again");
    if (both.passed)
        both.fields.insert(both.fields.begin(), sensor.fields.front());
    return both;
}

} // namespace ronny::bringup
