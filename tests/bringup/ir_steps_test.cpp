// Which IR sensor is which, and each sensor's offset and scale, against
// sensors made by the simulator's IR model (sim/ir_adc_model.hpp) with a
// known spread, read through the firmware's own correction and tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bringup/ir_identification.hpp"
#include "bringup/ir_wall_fit.hpp"
#include "sim/ir_adc_model.hpp"

extern "C" {
#include "core/sensor/sensor_calibration.h"
}

using namespace ronny::bringup;

namespace {

constexpr IrReadings kCorridorReadings = {140, 141, 139, 142, 65535};

IrReadings coveredIrReadings(ronny_ir_sensor sensor)
{
    IrReadings readings = kCorridorReadings;
    readings[sensor] = 95;
    return readings;
}

// What the sensor unit reports for a sensor whose voltage at true distance
// d is the nominal curve's at offsetMm + scale x d (a robot profile's
// ir_spread), under the calibration `correction` (the firmware's code).
int reportedByIrSensor(ronny_ir_sensor sensor, double trueMm, double offsetMm, double scale, IrCorrection correction)
{
    static const ronny::sim::IrAdcModel model;
    const ir_model kind = ir_model_of_sensor(sensor);
    const uint16_t adc = model.adcFor(kind, offsetMm + scale * trueMm);
    calibration_block block;
    calibration_init(&block, &sensor_calibration_layout);
    block.values[sensor_calibration_ir_offset(sensor) - 1] = static_cast<int16_t>(correction.offset);
    block.values[sensor_calibration_ir_scale(sensor) - 1] = static_cast<int16_t>(correction.scale);
    return ir_distance_mm(kind, sensor_calibration_correct_ir(&block, sensor, adc));
}

IrCorrection fittedIrCorrection(const StepOutcome &outcome)
{
    EXPECT_TRUE(outcome.passed) << outcome.reason;
    EXPECT_EQ(outcome.fields.size(), 2u);
    if (outcome.fields.size() != 2)
        return {};
    return {outcome.fields[0].value, outcome.fields[1].value};
}

} // namespace

TEST(IrIdentification, TheCoveredSensorIsTheOneThatMoved)
{
    std::string why;
    EXPECT_EQ(changedSensor(kCorridorReadings, coveredIrReadings(RONNY_IR_RIGHT_FRONT), &why), RONNY_IR_RIGHT_FRONT);
    // Out of range to 300 mm counts as moving.
    IrReadings front = kCorridorReadings;
    front[RONNY_IR_FRONT] = 300;
    EXPECT_EQ(changedSensor(kCorridorReadings, front, &why), RONNY_IR_FRONT);
    // Noise is no hand.
    IrReadings noisy = kCorridorReadings;
    noisy[RONNY_IR_LEFT_REAR] = 150;
    EXPECT_FALSE(changedSensor(kCorridorReadings, noisy, &why).has_value());
    EXPECT_NE(why.find("no reading moved"), std::string::npos);
    // Two hands: which one is meant?
    IrReadings two = coveredIrReadings(RONNY_IR_LEFT_FRONT);
    two[RONNY_IR_LEFT_REAR] = 90;
    EXPECT_FALSE(changedSensor(kCorridorReadings, two, &why).has_value());
    EXPECT_NE(why.find("more than one"), std::string::npos);
}

TEST(IrIdentification, TheRightPairSwappedFlipsTheAdcOrder)
{
    IrIdentification identification;
    EXPECT_FALSE(identification.outcome(0).passed);
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor)
        identification.record(static_cast<ronny_ir_sensor>(sensor), static_cast<ronny_ir_sensor>(sensor));
    StepOutcome straight = identification.outcome(0);
    ASSERT_TRUE(straight.passed);
    EXPECT_EQ(straight.fields[0].value, 0);
    EXPECT_EQ(straight.fields[0].ref, (FieldRef{CalUnit::Sensor, RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3}));

    identification.record(RONNY_IR_RIGHT_FRONT, RONNY_IR_RIGHT_REAR);
    EXPECT_FALSE(identification.outcome(0).passed); // only one of the pair swapped
    identification.record(RONNY_IR_RIGHT_REAR, RONNY_IR_RIGHT_FRONT);
    EXPECT_EQ(identification.outcome(0).fields[0].value, 1);
    EXPECT_EQ(identification.outcome(1).fields[0].value, 0);
}

TEST(IrIdentification, AnyOtherMixUpIsTheHarness)
{
    IrIdentification identification;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor)
        identification.record(static_cast<ronny_ir_sensor>(sensor), static_cast<ronny_ir_sensor>(sensor));
    identification.record(RONNY_IR_LEFT_FRONT, RONNY_IR_LEFT_REAR);
    const StepOutcome outcome = identification.outcome(0);
    EXPECT_FALSE(outcome.passed);
    EXPECT_NE(outcome.reason.find("covering left_front moved left_rear"), std::string::npos) << outcome.reason;
}

TEST(IrWallFit, ANominalSensorKeepsTheIdentity)
{
    for (int index = 0; index < RONNY_IR_COUNT; ++index) {
        const auto sensor = static_cast<ronny_ir_sensor>(index);
        const WallDistances at = wallDistancesFor(sensor);
        const IrCorrection fitted = fittedIrCorrection(irWallFitOutcome(sensor, at.nearMm, at.farMm, {}));
        EXPECT_EQ(fitted.offset, 0) << irSensorName(sensor);
        EXPECT_EQ(fitted.scale, 1024) << irSensorName(sensor);
    }
}

// A side sensor that reads 8 % far plus 15 mm, and a front one 6 % near
// less 20 mm: after the fit, the firmware's reading at each wall distance
// and halfway between is within the table's and the ADC's step of the truth.
TEST(IrWallFit, ASpreadSensorReadsTrueAfterTheFit)
{
    struct Spread {
        ronny_ir_sensor sensor;
        double offsetMm;
        double scale;
    };
    for (const Spread spread : {Spread{RONNY_IR_RIGHT_FRONT, 15.0, 1.08}, Spread{RONNY_IR_FRONT, -20.0, 0.94}}) {
        const WallDistances at = wallDistancesFor(spread.sensor);
        const auto reported = [&](double mm, IrCorrection correction) {
            return reportedByIrSensor(spread.sensor, mm, spread.offsetMm, spread.scale, correction);
        };
        const int nearBefore = reported(at.nearMm, {});
        const int farBefore = reported(at.farMm, {});
        ASSERT_GT(std::abs(farBefore - at.farMm), 20) << "the spread must show before the fit";
        const IrCorrection fitted =
            fittedIrCorrection(irWallFitOutcome(spread.sensor, nearBefore, farBefore, {}));
        const double tolerance = ir_model_of_sensor(spread.sensor) == IR_MODEL_LONG ? 12.0 : 4.0;
        for (const int mm : {at.nearMm, at.farMm})
            EXPECT_NEAR(reported(mm, fitted), mm, tolerance)
                << irSensorName(spread.sensor) << " at " << mm << " mm, offset " << fitted.offset << " scale "
                << fitted.scale;
        // Between the two a straight line in ADC counts cannot follow a
        // spread in millimetres exactly; it must halve the error at least.
        const int middleMm = (at.nearMm + at.farMm) / 2;
        const int errorBefore = std::abs(reported(middleMm, {}) - middleMm);
        const int errorAfter = std::abs(reported(middleMm, fitted) - middleMm);
        EXPECT_LE(2 * errorAfter, errorBefore) << irSensorName(spread.sensor) << " at " << middleMm << " mm";
        std::printf("%s spread %+.0f mm x %.2f: offset %d, scale %d; at %d mm off by %d mm before, %d after\n",
                    irSensorName(spread.sensor).c_str(), spread.offsetMm, spread.scale, fitted.offset,
                    fitted.scale, middleMm, errorBefore, errorAfter);

        // Fitted again under the new correction: it stays (a second pass
        // changes nothing more than a count).
        const IrCorrection again = fittedIrCorrection(
            irWallFitOutcome(spread.sensor, reported(at.nearMm, fitted), reported(at.farMm, fitted), fitted));
        EXPECT_NEAR(again.scale, fitted.scale, 0.02 * fitted.scale);
        EXPECT_NEAR(again.offset, fitted.offset, 6);
    }
}

TEST(IrWallFit, OutOfRangeOrReversedReadingsFail)
{
    EXPECT_FALSE(irWallFitOutcome(RONNY_IR_LEFT_REAR, 65535, 250, {}).passed);
    EXPECT_FALSE(irWallFitOutcome(RONNY_IR_LEFT_REAR, 0, 250, {}).passed);
    EXPECT_FALSE(irWallFitOutcome(RONNY_IR_LEFT_REAR, 250, 100, {}).passed);
}
