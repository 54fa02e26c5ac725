// The PD regulator, equations (3)-(6) of 2015 system section 3, every case.
#include <gtest/gtest.h>

#include "core/control/control_regulator.h"

namespace {

class Regulator : public ::testing::Test {
protected:
    void SetUp() override { control_regulator_init(&r); }
    // Sensor order of 0x40: left rear, left front, right front, right rear, front.
    void sample(uint16_t lr, uint16_t lf, uint16_t rf, uint16_t rr)
    {
        const uint16_t mm[RONNY_IR_COUNT] = {lr, lf, rf, rr, 500};
        control_regulator_sample(&r, mm);
    }
    control_regulator r;
};

TEST_F(Regulator, DefaultsAreThe2015Gains)
{
    EXPECT_EQ(r.kp, 3200);
    EXPECT_EQ(r.kd, 4640);
}

TEST_F(Regulator, BothSidesErrorIsLeftMinusRight)
{
    sample(150, 152, 130, 128);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    EXPECT_EQ(r.error_mm, 151 - 129);
    EXPECT_EQ(r.error_rate_mm_s, 0); // no previous sample yet
}

TEST_F(Regulator, BothSidesRateIsTheRateOfTheError)
{
    sample(150, 150, 130, 130);
    // Drifting right: left distance grows 4 mm, right shrinks 4 mm in 40 ms.
    sample(154, 154, 126, 126);
    EXPECT_EQ(r.error_mm, 28);
    EXPECT_EQ(r.error_rate_mm_s, 100 + 100); // dxv + dxh, each 4 mm / 40 ms
}

TEST_F(Regulator, OnlyLeftUsable)
{
    sample(150, 150, 130, 301);
    sample(154, 154, 130, 301);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT);
    EXPECT_EQ(r.error_mm, 154 - 140);
    EXPECT_EQ(r.error_rate_mm_s, 2 * 100);
}

TEST_F(Regulator, OnlyRightUsable)
{
    sample(RONNY_IR_ABOVE_RANGE, 150, 130, 130);
    sample(RONNY_IR_ABOVE_RANGE, 150, 126, 126);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_RIGHT);
    EXPECT_EQ(r.error_mm, 140 - 126);
    // The right wall coming closer means drifting right: the error grows.
    EXPECT_EQ(r.error_rate_mm_s, 2 * 100);
}

TEST_F(Regulator, NeitherSideUsable)
{
    sample(310, 150, 130, 400);
    EXPECT_EQ(r.usable_sides, 0);
    EXPECT_EQ(r.error_mm, 0);
    EXPECT_EQ(r.error_rate_mm_s, 0);
    EXPECT_EQ(control_regulator_output(&r, 200), 0);
}

TEST_F(Regulator, ThreeHundredMillimetresIsStillUsable)
{
    sample(300, 300, 140, 140);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    sample(300, 301, 140, 140);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_RIGHT);
}

TEST_F(Regulator, BelowRangeReadsAsCloseAndUsable)
{
    sample(RONNY_IR_BELOW_RANGE, RONNY_IR_BELOW_RANGE, 200, 200);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    EXPECT_EQ(r.error_mm, -200);
}

TEST_F(Regulator, ThreeHundredFiftyMillimetresPerSecondIsStillUsable)
{
    sample(140, 140, 140, 140);
    sample(154, 140, 140, 140); // 14 mm in 40 ms = 350 mm/s
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    sample(169, 140, 140, 140); // 15 mm = 375 mm/s
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_RIGHT);
}

TEST_F(Regulator, FallingFastIsAsUnusableAsRisingFast)
{
    sample(140, 140, 140, 140);
    sample(140, 140, 140, 125); // -15 mm: -375 mm/s
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT);
    sample(140, 140, 140, 111); // -14 mm: -350 mm/s
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
}

TEST_F(Regulator, RestartForgetsThePreviousSample)
{
    sample(140, 140, 140, 140);
    control_regulator_restart(&r);
    sample(200, 200, 140, 140); // a jump, but nothing to compare with
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    EXPECT_EQ(r.error_rate_mm_s, 0);
}

// The 2015 fixed point: (KP e + KD de) >> 16.
TEST_F(Regulator, OutputIsKpEPlusKdDeShiftedBy16)
{
    sample(150, 150, 130, 130);
    sample(154, 154, 126, 126); // e = 28, de = 200
    // (3200 * 28 + 4640 * 200) / 65536 = 15.53
    EXPECT_EQ(control_regulator_output(&r, 100), 15);
}

// An arithmetic shift rounds toward minus infinity: -15.53 is -16, and the
// smallest negative product is -1, not 0.
TEST_F(Regulator, NegativeOutputRoundsDownLikeTheShift)
{
    sample(130, 130, 150, 150);
    sample(126, 126, 154, 154); // e = -28, de = -200
    EXPECT_EQ(control_regulator_output(&r, 100), -16);
    control_regulator_restart(&r);
    sample(139, 139, 140, 140); // e = -1, de = 0: -3200 / 65536
    EXPECT_EQ(control_regulator_output(&r, 100), -1);
}

// KP 3200 is 0.0488 PWM per mm: 2 PWM for an offset of 41 mm, 1 for 40.
TEST_F(Regulator, DefaultGainIsThe2015LoopGain)
{
    sample(161, 161, 120, 120); // e = 41, de = 0
    EXPECT_EQ(control_regulator_output(&r, 200), 2); // 2.002
    control_regulator_restart(&r);
    sample(160, 160, 120, 120); // e = 40
    EXPECT_EQ(control_regulator_output(&r, 200), 1); // 1.95
}

TEST_F(Regulator, OutputIsLimitedToHalfTheSpeed)
{
    sample(150, 150, 130, 130);
    sample(154, 154, 126, 126);
    EXPECT_EQ(control_regulator_output(&r, 30), 15); // limit 15: just fits
    EXPECT_EQ(control_regulator_output(&r, 28), 14);
    EXPECT_EQ(control_regulator_output(&r, 0), 0);
}

TEST_F(Regulator, NegativeOutputIsLimitedToo)
{
    sample(130, 130, 150, 150);
    sample(126, 126, 154, 154); // e = -28, de = -200
    EXPECT_EQ(control_regulator_output(&r, 100), -16);
    EXPECT_EQ(control_regulator_output(&r, 20), -10);
}

TEST_F(Regulator, GainBytesAreUnitsOf32)
{
    control_regulator_set_kp_byte(&r, 100);
    control_regulator_set_kd_byte(&r, 145);
    EXPECT_EQ(r.kp, 3200);
    EXPECT_EQ(r.kd, 4640);
    control_regulator_set_kp_byte(&r, 255);
    control_regulator_set_kd_byte(&r, 0);
    EXPECT_EQ(r.kp, 8160);
    EXPECT_EQ(r.kd, 0);
    sample(150, 150, 130, 130); // e = 20
    EXPECT_EQ(control_regulator_output(&r, 255), 2); // 8160 * 20 / 65536 = 2.49
}

} // namespace

// The ground station's reading of the same rules over the relay's interval
// (every fifth sample, 200 ms apart): the rates are per second all the same.
TEST_F(Regulator, ASampleAfterAnyIntervalTakesItsRatesPerSecond)
{
    const uint16_t before[RONNY_IR_COUNT] = {150, 150, 130, 130, 500};
    const uint16_t after[RONNY_IR_COUNT] = {170, 170, 110, 110, 500};
    control_regulator_sample_after(&r, before, 200);
    control_regulator_sample_after(&r, after, 200);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT); // 100 mm/s each
    EXPECT_EQ(r.error_mm, 60);
    EXPECT_EQ(r.error_rate_mm_s, 100 + 100);
    // The same 20 mm in 40 ms is 500 mm/s: both sides unusable.
    control_regulator_sample_after(&r, before, CONTROL_REGULATOR_SAMPLE_MS);
    EXPECT_EQ(r.usable_sides, 0u);
    // No interval, no rate: as for a first sample.
    control_regulator_sample_after(&r, after, 0);
    EXPECT_EQ(r.usable_sides, CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    EXPECT_EQ(r.error_rate_mm_s, 0);
}
