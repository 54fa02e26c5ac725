// Each IR sensor's offset and scale (the sensor unit's ir_<sensor>_offset,
// ADC counts, and ir_<sensor>_scale, 1/1024): the person holds a board at
// two known distances in front of the sensor and the station reads what
// the sensor reports. The firmware turns a raw reading into
// round(raw x scale / 1024) + offset and then into millimetres on the
// nominal curve (firmware/core/sensor/sensor_calibration.c); the fit makes
// both known distances land on the curve's readings for them: the raw
// readings are the reported millimetres back through the curve and the
// calibration in use, and the straight line through the two points is the
// new scale and offset.
#ifndef RONNY_BRINGUP_IR_WALL_FIT_HPP
#define RONNY_BRINGUP_IR_WALL_FIT_HPP

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// The two distances a board is held at, chosen inside each model's span
// (the side sensors 71..304 mm, the front one 148..891 mm).
struct WallDistances {
    int nearMm = 0;
    int farMm = 0;
};
WallDistances wallDistancesFor(ronny_ir_sensor sensor);

// The ADC reading the nominal curve gives for `mm`: the one whose table
// entry is nearest (the middle of a run of equal entries).
int curveAdcFor(ronny_ir_sensor sensor, int mm);

struct IrCorrection {
    int offset = 0;   // ADC counts
    int scale = 1024; // 1/1024
};

// The sensor's two calibration fields.
FieldRef irOffsetField(ronny_ir_sensor sensor);
FieldRef irScaleField(ronny_ir_sensor sensor);
// The correction `set` holds for the sensor (the defaults where it holds none).
IrCorrection irCorrectionOf(const CalibrationSet &set, ronny_ir_sensor sensor);

// `reportedNearMm`, `reportedFarMm`: the sensor's readings with the board at
// wallDistancesFor(sensor), under the correction `inUse`.
StepOutcome irWallFitOutcome(ronny_ir_sensor sensor, int reportedNearMm, int reportedFarMm, IrCorrection inUse);

} // namespace ronny::bringup

#endif
