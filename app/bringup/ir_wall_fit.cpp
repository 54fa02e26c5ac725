#include "bringup/ir_wall_fit.hpp"

#include <cstdlib>

#include "bringup/fixed_point.hpp"
#include "bringup/ir_identification.hpp"

extern "C" {
#include "core/sensor/ir_distance.h"
#include "core/sensor/sensor_calibration.h"
}

namespace ronny::bringup {

WallDistances wallDistancesFor(ronny_ir_sensor sensor)
{
    return ir_model_of_sensor(sensor) == IR_MODEL_LONG ? WallDistances{200, 600} : WallDistances{100, 250};
}

int curveAdcFor(ronny_ir_sensor sensor, int mm)
{
    const ir_model model = ir_model_of_sensor(sensor);
    int bestError = -1;
    int runFirst = 0;
    int runLast = 0;
    for (int adc = ir_first_adc(model); adc <= ir_last_adc(model); ++adc) {
        const int error = std::abs(static_cast<int>(ir_distance_mm(model, static_cast<uint16_t>(adc))) - mm);
        if (bestError < 0 || error < bestError) {
            bestError = error;
            runFirst = runLast = adc;
        } else if (error == bestError && runLast == adc - 1) {
            runLast = adc;
        }
    }
    return (runFirst + runLast) / 2;
}

FieldRef irOffsetField(ronny_ir_sensor sensor)
{
    return {CalUnit::Sensor, sensor_calibration_ir_offset(sensor)};
}

FieldRef irScaleField(ronny_ir_sensor sensor)
{
    return {CalUnit::Sensor, sensor_calibration_ir_scale(sensor)};
}

IrCorrection irCorrectionOf(const CalibrationSet &set, ronny_ir_sensor sensor)
{
    const FieldRef offset = irOffsetField(sensor);
    const FieldRef scale = irScaleField(sensor);
    return {set.valueOrDefault(offset.unit, offset.field), set.valueOrDefault(scale.unit, scale.field)};
}

// A reading the curve can take back to an ADC value: inside the span.
static bool onTheCurve(int mm)
{
    return mm != RONNY_IR_BELOW_RANGE && mm != RONNY_IR_ABOVE_RANGE;
}

// The raw ADC reading, in 1/1024 counts, behind a reported distance under
// the correction in use: corrected = raw x scale / 1024 + offset.
static int64_t rawAdc1024(ronny_ir_sensor sensor, int reportedMm, IrCorrection inUse)
{
    return roundedRatio(int64_t{curveAdcFor(sensor, reportedMm) - inUse.offset} * 1024 * 1024, inUse.scale);
}

StepOutcome irWallFitOutcome(ronny_ir_sensor sensor, int reportedNearMm, int reportedFarMm, IrCorrection inUse)
{
    const std::string name = irSensorName(sensor);
    const WallDistances at = wallDistancesFor(sensor);
    if (!onTheCurve(reportedNearMm) || !onTheCurve(reportedFarMm))
        return StepOutcome::fail(name + " reads out of its range at " + std::to_string(at.nearMm) + " or " +
                                 std::to_string(at.farMm) + " mm: is the board in front of it?");
    const int64_t rawNear = rawAdc1024(sensor, reportedNearMm, inUse);
    const int64_t rawFar = rawAdc1024(sensor, reportedFarMm, inUse);
    if (rawNear <= rawFar)
        return StepOutcome::fail(name + " read " + std::to_string(reportedNearMm) + " mm near and " +
                                 std::to_string(reportedFarMm) + " mm far: the near reading must be the shorter");
    const int64_t targetNear = curveAdcFor(sensor, at.nearMm);
    const int64_t targetFar = curveAdcFor(sensor, at.farMm);
    const auto scale = static_cast<int>(roundedRatio((targetNear - targetFar) * 1024 * 1024, rawNear - rawFar));
    const auto offset = static_cast<int>(targetNear - roundedRatio(rawNear * scale, int64_t{1024} * 1024));
    const FieldRef offsetField = irOffsetField(sensor);
    const FieldRef scaleField = irScaleField(sensor);
    const std::string figures = name + " read " + std::to_string(reportedNearMm) + " and " +
                                std::to_string(reportedFarMm) + " mm at " + std::to_string(at.nearMm) + " and " +
                                std::to_string(at.farMm) + " mm: offset " + std::to_string(offset) + ", scale " +
                                std::to_string(scale);
    if (!fieldRange(CalUnit::Sensor, offsetField.field).contains(offset) ||
        !fieldRange(CalUnit::Sensor, scaleField.field).contains(scale))
        return StepOutcome::fail(figures + " is more than the calibration corrects: the sensor or its wiring");
    return StepOutcome::pass(figures, {{offsetField, offset}, {scaleField, scale}});
}

} // namespace ronny::bringup
