// The brake lead (the control unit's brake_lead_mm): the firmware starts
// the active brake when the distance left is at most
// speed x brake_mm_per_100_pwm / 100 + brake_lead_mm
// (firmware/core/control/control_motion.c). A coast test stops the robot
// from the manual speed (CONTROL_MANUAL_SPEED) with the same brake and
// measures how far it rolls (StoppingDistance): the lead is that distance
// less the speed's share, plus the odometry's step (the firmware sees its
// travel in steps of ODOMETRY_TICKS_PER_MESSAGE ticks of a wheel and so
// brakes up to a step late: the default lead of 4 mm is that step). A
// robot that stops in less than the speed's share gets the step alone. The
// distance is in the odometry's millimetres of the distance_per_tick in
// use; with a new distance_per_tick from the same bring-up it is scaled to
// the new one first.
#ifndef RONNY_BRINGUP_BRAKE_LEAD_HPP
#define RONNY_BRINGUP_BRAKE_LEAD_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// The PWM of manual driving, from which the coast test stops.
int manualDrivePwm();

StepOutcome brakeLeadOutcome(int stoppingMm, int brakeMmPer100Pwm, int distancePerTickUsed, int distancePerTickNew);

} // namespace ronny::bringup

#endif
