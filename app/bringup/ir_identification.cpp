#include "bringup/ir_identification.hpp"

#include <cstdlib>

namespace ronny::bringup {

std::string irSensorName(ronny_ir_sensor sensor)
{
    return ronny_ir_sensor_name(sensor);
}

// A reading as a distance to compare: nothing in range is far away.
static int comparableMm(uint16_t reading)
{
    constexpr int kBeyondEveryRangeMm = 1000;
    return reading == RONNY_IR_ABOVE_RANGE ? kBeyondEveryRangeMm : reading;
}

std::optional<ronny_ir_sensor> changedSensor(const IrReadings &before, const IrReadings &now, std::string *why)
{
    int largest = 0;
    int second = 0;
    int which = 0;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const int change = std::abs(comparableMm(now[sensor]) - comparableMm(before[sensor]));
        if (change > largest) {
            second = largest;
            largest = change;
            which = sensor;
        } else if (change > second) {
            second = change;
        }
    }
    if (largest < kCoverChangeMm) {
        *why = "no reading moved by " + std::to_string(kCoverChangeMm) + " mm or more";
        return std::nullopt;
    }
    if (2 * second > largest) {
        *why = "more than one reading moved (" + std::to_string(largest) + " and " + std::to_string(second) + " mm)";
        return std::nullopt;
    }
    return static_cast<ronny_ir_sensor>(which);
}

void IrIdentification::record(ronny_ir_sensor covered, ronny_ir_sensor seen)
{
    seen_[covered] = seen;
}

StepOutcome IrIdentification::outcome(int currentRightFrontOnAdc3) const
{
    bool pairSwapped = false;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const auto covered = static_cast<ronny_ir_sensor>(sensor);
        if (!seen_[covered])
            return StepOutcome::fail(irSensorName(covered) + " has not been covered yet");
        const ronny_ir_sensor seen = *seen_[covered];
        const bool rightPairCrossed = (covered == RONNY_IR_RIGHT_FRONT && seen == RONNY_IR_RIGHT_REAR) ||
                                      (covered == RONNY_IR_RIGHT_REAR && seen == RONNY_IR_RIGHT_FRONT);
        if (rightPairCrossed)
            pairSwapped = true;
        else if (seen != covered)
            return StepOutcome::fail("covering " + irSensorName(covered) + " moved " + irSensorName(seen) +
                                     ": the harness is wired otherwise, which no calibration field corrects");
    }
    if (pairSwapped && (*seen_[RONNY_IR_RIGHT_FRONT] != RONNY_IR_RIGHT_REAR ||
                        *seen_[RONNY_IR_RIGHT_REAR] != RONNY_IR_RIGHT_FRONT))
        return StepOutcome::fail("right_front and right_rear moved the same reading: cover each again");
    const int value = pairSwapped ? 1 - currentRightFrontOnAdc3 : currentRightFrontOnAdc3;
    const FieldRef field{CalUnit::Sensor, RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3};
    return StepOutcome::pass(pairSwapped ? "the right front and rear readings were swapped: right_front_on_adc3 " +
                                               std::to_string(value) + " puts them right"
                                         : "every sensor moved its own reading",
                             {{field, value}});
}

} // namespace ronny::bringup
