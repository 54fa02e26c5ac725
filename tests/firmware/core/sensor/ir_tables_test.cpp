// The generated lookup tables against the corrected polynomials and the
// figures of the 2015 tables, to the millimetre.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sensor/ir_distance.h"
#include "core/sensor/ir_polynomial.h"

namespace {

const ir_model kModels[] = {IR_MODEL_SHORT, IR_MODEL_LONG};

// Every entry of the span is round half up of 10 P(x), inside the model's
// range, and the table never rises with the ADC value.
TEST(IrTables, EveryEntryOfTheSpanIsTheRoundedPolynomial)
{
    for (ir_model model : kModels) {
        uint16_t previous = RONNY_IR_ABOVE_RANGE;
        for (uint16_t adc = ir_first_adc(model); adc <= ir_last_adc(model); adc++) {
            SCOPED_TRACE("model " + std::to_string(model) + " adc " + std::to_string(adc));
            const double mm = 10.0 * ir_polynomial_cm(model, adc);
            const uint16_t entry = ir_distance_mm(model, adc);
            EXPECT_EQ(entry, static_cast<uint16_t>(std::floor(mm + 0.5)));
            EXPECT_LE(entry, previous);
            previous = entry;
        }
    }
}

TEST(IrTables, SpansAreThoseOfThe2015Tables)
{
    EXPECT_EQ(IR_SHORT_TABLE_LENGTH, 461u);
    EXPECT_EQ(IR_LONG_TABLE_LENGTH, 411u);
    EXPECT_EQ(ir_first_adc(IR_MODEL_SHORT), 190u);
    EXPECT_EQ(ir_last_adc(IR_MODEL_SHORT), 650u);
    EXPECT_EQ(ir_first_adc(IR_MODEL_LONG), 140u);
    EXPECT_EQ(ir_last_adc(IR_MODEL_LONG), 550u);
}

// The farthest distances the protocol header gives the control unit (its
// plausibility check, control_readings.h) are the tables' first entries.
TEST(IrTables, TheFarthestDistancesOfTheProtocolAreTheTablesFirstEntries)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, ir_first_adc(IR_MODEL_SHORT)), RONNY_IR_SIDE_FARTHEST_MM);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, ir_first_adc(IR_MODEL_LONG)), RONNY_IR_FRONT_FARTHEST_MM);
    for (uint16_t adc = 0; adc <= IR_ADC_MAX; ++adc) {
        const uint16_t side = ir_distance_mm(IR_MODEL_SHORT, adc), front = ir_distance_mm(IR_MODEL_LONG, adc);
        EXPECT_TRUE(side == RONNY_IR_ABOVE_RANGE || side <= RONNY_IR_SIDE_FARTHEST_MM) << adc;
        EXPECT_TRUE(front == RONNY_IR_ABOVE_RANGE || front <= RONNY_IR_FRONT_FARTHEST_MM) << adc;
    }
}

// Sensors 1-4 (GP2Y0A21): the span ends and points in between.
TEST(IrTables, ShortRangeFigures)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 190), 304); // 304.19
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 200), 286); // 286.29
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 250), 217); // 216.62
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 300), 172); // 172.23
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 350), 144); // 144.06
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 400), 125); // 125.16
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 500), 98);  // 97.61
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 600), 75);  // 75.24
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 650), 71);  // 70.59
}

// Sensor 5 (GP2Y0A02YK, front).
TEST(IrTables, LongRangeFigures)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 140), 891); // 891.4998: the closest call
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 150), 823); // 823.37
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 200), 594); // 594.24
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 250), 475); // 474.98
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 300), 401); // 400.61
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 400), 293); // 293.13
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 500), 214); // 214.33
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 550), 148); // 148.02
}

// Below the span the sensor sees nothing in range (too far), above it the
// object is too close; a value beyond 10 bits counts as too close.
TEST(IrTables, OutsideTheSpanAreTheRangeMarkers)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 0), RONNY_IR_ABOVE_RANGE);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 189), RONNY_IR_ABOVE_RANGE); // 306.07 mm
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 651), RONNY_IR_BELOW_RANGE); // past the minimum
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, IR_ADC_MAX), RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 0), RONNY_IR_ABOVE_RANGE);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 139), RONNY_IR_ABOVE_RANGE); // 898.84 mm
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 551), RONNY_IR_BELOW_RANGE); // 146.03 mm
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, IR_ADC_MAX), RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 4000), RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 65535), RONNY_IR_BELOW_RANGE);
}

// Equation (7) turns upward past ADC 651: inside the span it only falls.
TEST(IrTables, ShortRangePolynomialHasItsMinimumJustPastTheSpan)
{
    EXPECT_LT(ir_polynomial_cm(IR_MODEL_SHORT, 651), ir_polynomial_cm(IR_MODEL_SHORT, 650));
    EXPECT_GT(ir_polynomial_cm(IR_MODEL_SHORT, 652), ir_polynomial_cm(IR_MODEL_SHORT, 651));
}

TEST(IrTables, FrontSensorIsTheLongRangeModel)
{
    EXPECT_EQ(ir_model_of_sensor(RONNY_IR_FRONT), IR_MODEL_LONG);
    EXPECT_EQ(ir_model_of_sensor(RONNY_IR_LEFT_REAR), IR_MODEL_SHORT);
    EXPECT_EQ(ir_model_of_sensor(RONNY_IR_LEFT_FRONT), IR_MODEL_SHORT);
    EXPECT_EQ(ir_model_of_sensor(RONNY_IR_RIGHT_FRONT), IR_MODEL_SHORT);
    EXPECT_EQ(ir_model_of_sensor(RONNY_IR_RIGHT_REAR), IR_MODEL_SHORT);
}

} // namespace
