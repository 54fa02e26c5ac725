// The readings the control unit will not use (control_readings.h), fed as
// 0x40 frames on the bus: what the regulator and the mapping then see, and
// the 0x38 reports on the bus to the PC, as exact bytes.
#include <gtest/gtest.h>

#include "core/bus/bus_address.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::Fixture;
using control_test::kOpen;
using control_test::kWallMm;

namespace {

constexpr uint16_t kWrappedFarFar = 32767; // a 2015 sensor unit's 65535 + 65535, halved in 16 bits

std::vector<std::vector<uint8_t>> implausibleReports(const Fixture &f)
{
    std::vector<std::vector<uint8_t>> out;
    for (const auto &frame : f.rec.framesWith(RONNY_HDR_IMPLAUSIBLE_READINGS)) {
        EXPECT_EQ(frame.address, BUS_ADDRESS_COMM);
        out.push_back(frame.bytes);
    }
    return out;
}

} // namespace

TEST(ControlReadings, InRangeReadingsAndTheMarkersAreUsedAsTheyCame)
{
    Fixture f;
    f.sensors(140, 141, 139, 80, 630);
    f.sensors(kOpen, RONNY_IR_BELOW_RANGE, 304, 71, 891);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_LEFT_REAR], kOpen);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_LEFT_FRONT], RONNY_IR_BELOW_RANGE);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], 304);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_FRONT], 891);
    f.ticks(600);
    EXPECT_TRUE(implausibleReports(f).empty());
}

TEST(ControlReadings, AReadingAboveItsSensorsRangeIsNothingWithinRange)
{
    Fixture f;
    // 305 mm beside, 892 mm ahead: farther than either model reads; 32767:
    // the wrapped sum of two out-of-range markers.
    f.sensors(305, kWrappedFarFar, kWallMm, kWallMm, 892);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_LEFT_REAR], kOpen);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_LEFT_FRONT], kOpen);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_FRONT], kOpen);
    EXPECT_EQ(f.unit.regulator.usable_sides, CONTROL_SIDE_RIGHT) << "the left side is dropped";
    f.ticks(1);
    // Bits 0, 1 and 4: left rear, left front, front.
    ASSERT_EQ(implausibleReports(f).size(), 1u);
    EXPECT_EQ(implausibleReports(f)[0], (std::vector<uint8_t>{RONNY_HDR_IMPLAUSIBLE_READINGS, 0x13}));
}

TEST(ControlReadings, ASideThatHalvesIsNotUsedAndTheNextReadingIsJudgedAgainstIt)
{
    Fixture f;
    f.sensors(kWallMm, kWallMm, 290, kWallMm, 630);
    f.sensors(kWallMm, kWallMm, 300, kWallMm, 630);
    // A wall at 300 mm going out of range: 2015's 300 + 65535 reads 149,
    // a false wall beside the robot.
    f.sensors(kWallMm, kWallMm, 149, kWallMm, 630);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], kOpen);
    // 149 again: judged against the 149 before, which came after a
    // refused reading: believed 40 ms later (a wall that is really there).
    f.sensors(kWallMm, kWallMm, 149, kWallMm, 630);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], 149);
    f.sensors(kWallMm, kWallMm, 149, kWallMm, 630);
    // Half and 10 mm (the noise) is still a halving; a millimetre more is not.
    f.sensors(kWallMm, kWallMm, 84, kWallMm, 630);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], kOpen);
    f.sensors(kWallMm, kWallMm, 169, kWallMm, 630);
    f.sensors(kWallMm, kWallMm, 169, kWallMm, 630);
    f.sensors(kWallMm, kWallMm, 95, kWallMm, 630);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], 95);
}

TEST(ControlReadings, AWallComingIntoViewIsNoHalving)
{
    // The project's sensor unit averages the ADC values: between "far" and
    // a wall at 123 mm it reports one reading of 264 mm.
    Fixture f;
    f.sensors(kOpen, kOpen, kWallMm, kWallMm, 630);
    f.sensors(264, kOpen, kWallMm, kWallMm, 630);
    f.sensors(123, kOpen, kWallMm, kWallMm, 630);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_LEFT_REAR], 123);
    f.ticks(600);
    EXPECT_TRUE(implausibleReports(f).empty());
}

TEST(ControlReadings, WhileTurningOnlyTheFrontIsJudgedForAHalving)
{
    Fixture f;
    f.sensors(kWallMm, kWallMm, 290, kWallMm, 230);
    f.sensors(kWallMm, kWallMm, 280, kWallMm, 232);
    f.unit.motion.kind = CONTROL_MOTION_ROTATE; // a turn sweeps the sides across a corner
    // ... and turns the front away from its wall: 2015's 232 + 65535 reads 115.
    f.sensors(kWallMm, kWallMm, 120, kWallMm, 115);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_RIGHT_FRONT], 120);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_FRONT], kOpen);
}

TEST(ControlReadings, AFrontReadingRightAfterAWrapIsNotUsedWhenItIsAtMostHalfTheRange)
{
    Fixture f;
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, kWrappedFarFar);
    // 2015's 65535 + 880: a wall at 880 mm read as one at 439 mm.
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, 439);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_FRONT], kOpen);
    EXPECT_EQ(control_motion_front_now(&f.unit.motion), kOpen) << "no wall ahead for the motion";
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, 877);
    EXPECT_EQ(control_motion_front_now(&f.unit.motion), 877);
    // After the marker itself (the project's sensor unit) a near reading is
    // a wall that came into view, as when the robot turned to face it.
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, kOpen);
    f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, 230);
    EXPECT_EQ(f.unit.sensors_mm[RONNY_IR_FRONT], 230);
}

TEST(ControlReadings, ReportsGoAtMostOnceASecondAndOnlyWhenThereWereAny)
{
    Fixture f;
    for (int i = 0; i < 100; ++i) { // 4 s of 25 Hz readings, the front always wrapped
        f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, kWrappedFarFar);
        f.ticks(20);
    }
    EXPECT_EQ(implausibleReports(f).size(), 4u) << "at 0, 1, 2 and 3 s";
    for (int i = 0; i < 100; ++i) {
        f.sensors(kWallMm, kWallMm, kWallMm, kWallMm, 630);
        f.ticks(20);
    }
    EXPECT_EQ(implausibleReports(f).size(), 5u) << "the last second's, at 4 s; then none";
    for (const auto &report : implausibleReports(f))
        EXPECT_EQ(report, (std::vector<uint8_t>{RONNY_HDR_IMPLAUSIBLE_READINGS, 0x10}));
    EXPECT_EQ(f.unit.readings.unusable[RONNY_IR_FRONT], 100u);
}
