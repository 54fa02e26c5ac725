#include "bringup/tape_threshold.hpp"

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

StepOutcome tapeThresholdOutcome(int tapeReading, int floorReading)
{
    const std::string figures = "tape " + std::to_string(tapeReading) + ", floor " + std::to_string(floorReading);
    if (tapeReading - floorReading < kMinTapeContrast)
        return StepOutcome::fail(figures + ": the tape must read at least " + std::to_string(kMinTapeContrast) +
                                 " above the floor (is the tape under the sensor, the robot on a white floor?)");
    const auto value = static_cast<int>(roundedRatio(int64_t{128} * (tapeReading - floorReading), 255 - floorReading));
    const FieldRef field{CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD};
    return StepOutcome::pass(figures + ": tape_threshold " + std::to_string(value), {{field, value}});
}

} // namespace ronny::bringup
