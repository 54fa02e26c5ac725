#include "bringup/encoder_crossing.hpp"

#include <cstdlib>

namespace ronny::bringup {

StepOutcome encoderCrossingOutcome(int distanceMm, int rotationUnits, int currentEncodersCrossed)
{
    const std::string figures =
        " (" + std::to_string(distanceMm) + " mm, " + std::to_string(rotationUnits) + " rotation units)";
    if (std::abs(distanceMm) < kCrossingMinDistanceMm || std::abs(rotationUnits) < kCrossingMinRotationUnits)
        return StepOutcome::fail("the robot has not moved far enough along a left curve yet" + figures);
    if (distanceMm < 0)
        return StepOutcome::fail("forward was counted as backward" + figures +
                                 ": an encoder's B channel is wired the other way round");
    const FieldRef field{CalUnit::Sensor, RONNY_SENSOR_CAL_ENCODERS_CROSSED};
    if (rotationUnits > 0)
        return StepOutcome::pass("a left curve counts as a left turn" + figures,
                                 {{field, currentEncodersCrossed}});
    const int value = 1 - currentEncodersCrossed;
    return StepOutcome::pass("a left curve counted as a right turn" + figures + ": encoders_crossed " +
                                 std::to_string(value) + " puts it right",
                             {{field, value}});
}

} // namespace ronny::bringup
