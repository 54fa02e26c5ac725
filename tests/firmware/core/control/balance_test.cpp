// Motor balance learning: the learned trim moves against the regulator.
#include <gtest/gtest.h>

#include "core/control/control_balance.h"

namespace {

class Balance : public ::testing::Test {
protected:
    void SetUp() override
    {
        control_drive_init(&d);
        control_regulator_init(&r);
        control_drive_request(&d, CONTROL_PATTERN_FORWARD, 200, 1);
        for (int i = 0; i < 200; ++i)
            control_drive_tick(&d, 0);
    }
    // One 0x40 with both walls at these distances, then the learning step.
    void sample(uint16_t left, uint16_t right)
    {
        const uint16_t mm[RONNY_IR_COUNT] = {left, left, right, right, RONNY_IR_ABOVE_RANGE};
        control_regulator_sample(&r, mm);
        control_balance_learn(&d, &r);
    }
    control_drive d;
    control_regulator r;
};

// Right of the centre line (left wall farther): the regulator slows the left
// motor, so the left one is too fast and the learned trim goes negative.
TEST_F(Balance, LearnsAgainstTheRegulatorsOutput)
{
    sample(180, 100); // e = 80: u = 3
    EXPECT_EQ(control_regulator_output(&r, d.current_speed), 3);
    EXPECT_EQ(d.learned_trim_256, -3 * CONTROL_BALANCE_LEARN_PER_PWM);
    sample(180, 100);
    EXPECT_EQ(d.learned_trim_256, -6 * CONTROL_BALANCE_LEARN_PER_PWM);
    control_regulator_restart(&r); // no derivative across the jump
    sample(100, 180);              // left of it: e = -80, u = -4
    EXPECT_EQ(d.learned_trim_256, -2 * CONTROL_BALANCE_LEARN_PER_PWM);
}

TEST_F(Balance, StaysWithinItsLimit)
{
    for (int i = 0; i < 2000; ++i)
        sample(250, 100);
    EXPECT_EQ(d.learned_trim_256, -CONTROL_BALANCE_LIMIT * 256);
}

TEST_F(Balance, LearnsNothingWithOneWallSlowlyOrWhenNotRegulated)
{
    sample(180, RONNY_IR_ABOVE_RANGE);
    EXPECT_EQ(d.learned_trim_256, 0);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, 200, 0);
    sample(180, 100);
    EXPECT_EQ(d.learned_trim_256, 0);
    control_drive_request(&d, CONTROL_PATTERN_FORWARD, CONTROL_BALANCE_MIN_SPEED - 2, 1);
    for (int i = 0; i < 200; ++i)
        control_drive_tick(&d, 0);
    sample(180, 100);
    EXPECT_EQ(d.learned_trim_256, 0);
}

} // namespace
