// The tape threshold (the sensor unit's tape_threshold, 1/256 of the way
// from the floor's reading to 5 V): the person sends calibrate_tape_sensor
// (0xD0) with the black tape under the robot's reflectance sensor, then
// again on the white floor; each tape_reference (0x70) answer carries the
// sensor's reading, 0..255. The threshold puts the reference halfway
// between the two: the firmware's reference is
// floor + (255 - floor) x threshold / 256 (firmware/core/sensor/reflectance.h),
// so threshold = 128 x (tape - floor) / (255 - floor), rounded once. The
// last calibration, on the floor, leaves the reference set from the floor.
#ifndef RONNY_BRINGUP_TAPE_THRESHOLD_HPP
#define RONNY_BRINGUP_TAPE_THRESHOLD_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// The tape must read this much above the floor to be told apart.
constexpr int kMinTapeContrast = 20;

StepOutcome tapeThresholdOutcome(int tapeReading, int floorReading);

} // namespace ronny::bringup

#endif
