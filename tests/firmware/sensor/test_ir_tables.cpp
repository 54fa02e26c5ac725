// The generated lookup tables against the seed's polynomials.
#include <gtest/gtest.h>

#include <cmath>

#include "ir_distance.h"
#include "ir_polynomial.h"

namespace {

const ir_model kModels[] = {IR_MODEL_SHORT, IR_MODEL_LONG};

TEST(IrTables, EveryEntryFollowsItsPolynomial)
{
    for (ir_model model : kModels) {
        const double min_mm = ir_model_min_mm(model);
        const double max_mm = ir_model_max_mm(model);
        for (uint16_t adc = 0; adc <= IR_ADC_MAX; adc++) {
            const double y = ir_polynomial_mm(model, adc);
            const uint16_t mm = ir_distance_mm(model, adc);
            if (y < min_mm) {
                EXPECT_EQ(mm, RONNY_IR_BELOW_RANGE) << "model " << model << " adc " << adc;
            } else if (y > max_mm) {
                EXPECT_EQ(mm, RONNY_IR_ABOVE_RANGE) << "model " << model << " adc " << adc;
            } else {
                EXPECT_LE(std::fabs(mm - y), 0.5) << "model " << model << " adc " << adc;
                EXPECT_GE(mm, min_mm);
                EXPECT_LE(mm, max_mm);
            }
        }
    }
}

// Values worked out by hand from equation (7) for sensors 1-4.
TEST(IrTables, ShortRangeKnownPoints)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 0), 107);   // a0 = 107.09
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 30), 88);   // 87.86
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 300), 118); // 117.86
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 350), 201); // 200.85
}

// The range ends of sensors 1-4 (71 and 304 mm) as the polynomial crosses them.
TEST(IrTables, ShortRangeEnds)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 62), 71);  // 71.05: last inside
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 63), RONNY_IR_BELOW_RANGE); // 70.58
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 251), RONNY_IR_BELOW_RANGE); // 70.86
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 252), 72); // 71.55
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 391), 303); // 303.20: last inside
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 392), RONNY_IR_ABOVE_RANGE); // 306.14
}

TEST(IrTables, ShortRangeOutOfRange)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 100), RONNY_IR_BELOW_RANGE); // 56.0 mm
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 500), RONNY_IR_ABOVE_RANGE); // 786 mm
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, IR_ADC_MAX), RONNY_IR_ABOVE_RANGE);
}

// Equation (8) for sensor 5.
TEST(IrTables, LongRangeKnownPointsAndEnd)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 0), 367);  // b0 = 366.79
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 30), 265); // 265.30
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 84), 148); // 148.41: last inside
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 85), RONNY_IR_BELOW_RANGE); // 146.81
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 300), RONNY_IR_BELOW_RANGE); // negative
}

// Equation (8) never exceeds 891 mm on 0..1023 (its top is 366.8 mm at 0),
// so sensor 5's table never says "above range".
TEST(IrTables, LongRangePolynomialNeverLeavesTheTopOfTheRange)
{
    for (uint16_t adc = 0; adc <= IR_ADC_MAX; adc++) {
        EXPECT_NE(ir_distance_mm(IR_MODEL_LONG, adc), RONNY_IR_ABOVE_RANGE) << adc;
    }
}

TEST(IrTables, ReadingsAbove10BitsAreReadAsFullScale)
{
    EXPECT_EQ(ir_distance_mm(IR_MODEL_SHORT, 4000), ir_distance_mm(IR_MODEL_SHORT, IR_ADC_MAX));
    EXPECT_EQ(ir_distance_mm(IR_MODEL_LONG, 65535), ir_distance_mm(IR_MODEL_LONG, IR_ADC_MAX));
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
