#include "bringup/brake_lead.hpp"

#include <algorithm>

#include "bringup/fixed_point.hpp"

extern "C" {
#include "core/control/control_manual.h"
#include "core/sensor/odometry.h"
}

namespace ronny::bringup {

int manualDrivePwm()
{
    return CONTROL_MANUAL_SPEED;
}

StepOutcome brakeLeadOutcome(int stoppingMm, int brakeMmPer100Pwm, int distancePerTickUsed, int distancePerTickNew)
{
    const auto trueStoppingMm =
        static_cast<int>(roundedRatio(int64_t{stoppingMm} * distancePerTickNew, distancePerTickUsed));
    // As the firmware computes it: whole millimetres, truncated.
    const int speedShareMm = manualDrivePwm() * brakeMmPer100Pwm / 100;
    // One wheel's step is twice the centre's distance per tick (1/256 mm).
    const auto stepMm = static_cast<int>(roundedRatio(int64_t{2} * ODOMETRY_TICKS_PER_MESSAGE * distancePerTickNew, 256));
    const int lead = std::max(trueStoppingMm - speedShareMm, 0) + stepMm;
    const FieldRef field{CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_LEAD_MM};
    const std::string figures = "stopped in " + std::to_string(trueStoppingMm) + " mm from PWM " +
                                std::to_string(manualDrivePwm()) + ", " + std::to_string(speedShareMm) +
                                " mm of it the speed's share, the odometry's step " + std::to_string(stepMm) +
                                " mm: brake_lead_mm " + std::to_string(lead);
    return fieldOutcome(field, lead, figures, "run the test again");
}

} // namespace ronny::bringup
