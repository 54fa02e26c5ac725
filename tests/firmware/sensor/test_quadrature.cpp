#include <gtest/gtest.h>

#include "quadrature.h"

namespace {

// Left wheel forward: A leads B. Rising A with B low, falling A with B high.
TEST(Quadrature, LeftWheelForwardWhenALeadsB)
{
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 1, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 0, 1), 1);
}

TEST(Quadrature, LeftWheelBackwardWhenBLeadsA)
{
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 1, 1), -1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 0, 0), -1);
}

// The encoders face each other: the right wheel's signals are mirrored.
TEST(Quadrature, RightWheelIsMirrored)
{
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_RIGHT, 1, 1), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_RIGHT, 0, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_RIGHT, 1, 0), -1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_RIGHT, 0, 1), -1);
}

TEST(Quadrature, AnyNonZeroLevelIsHigh)
{
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 0x80, 0), 1);
    EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, 0x08, 0x20), -1);
}

// A whole forward revolution of the A/B pattern gives forward on every edge
// of A, for both wheels with their own phase.
TEST(Quadrature, FullCycleForward)
{
    // Quadrature states (A, B) in forward order for the left wheel.
    const uint8_t left[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int step = 0; step < 4; step++) {
        const uint8_t *before = left[step];
        const uint8_t *after = left[(step + 1) % 4];
        if (before[0] != after[0]) { // an edge of A
            EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_LEFT, after[0], after[1]), 1);
            // The mirror image for the right wheel: B inverted.
            EXPECT_EQ(quadrature_direction(SENSOR_WHEEL_RIGHT, after[0],
                                           static_cast<uint8_t>(!after[1])),
                      1);
        }
    }
}

} // namespace
