#include <gtest/gtest.h>

#include "core/sensor/encoder_wiring.h"
#include "core/sensor/quadrature.h"

namespace {

// WHEEL_ENC_L (INT0, PB0), as the 2015 code counts it: a rising A with B
// high is -1, with B low +1.
TEST(Quadrature, LeftConnectorCountsBackwardWhenBIsHigh)
{
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 1, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 1, 1), -1);
}

// WHEEL_ENC_R (INT1, PB1) is the mirror image: B high is +1.
TEST(Quadrature, RightConnectorIsMirrored)
{
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_R, 1, 1), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_R, 1, 0), -1);
}

// A falling edge of A reads the other way round.
TEST(Quadrature, FallingEdgesReadTheOtherWay)
{
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 0, 1), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 0, 0), -1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_R, 0, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_R, 0, 1), -1);
}

TEST(Quadrature, AnyNonZeroLevelIsHigh)
{
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 0x80, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_ENCODER_L, 0x08, 0x20), -1);
}

// The harness of the 2015 robot: WHEEL_ENC_L's encoder turns with the right
// wheel, WHEEL_ENC_R's with the left one, and the two maps are inverse.
TEST(EncoderWiring, ThePairIsCrossedAsOnThe2015Robot)
{
    EXPECT_EQ(SENSOR_ENCODERS_CROSSED, 1);
    EXPECT_EQ(sensor_encoder_wheel(SENSOR_ENCODER_L), SENSOR_WHEEL_RIGHT);
    EXPECT_EQ(sensor_encoder_wheel(SENSOR_ENCODER_R), SENSOR_WHEEL_LEFT);
    for (sensor_wheel wheel : {SENSOR_WHEEL_LEFT, SENSOR_WHEEL_RIGHT})
        EXPECT_EQ(sensor_encoder_wheel(sensor_wheel_encoder(wheel)), wheel);
}

} // namespace
