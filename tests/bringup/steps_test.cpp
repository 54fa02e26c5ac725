// The bring-up steps' arithmetic against figures worked out by hand from
// the robot's facts (docs/robot-profiles.md, firmware/core/sensor/reflectance.h).
#include <utility>

#include <gtest/gtest.h>

#include "bringup/brake_lead.hpp"
#include "bringup/distance_scale.hpp"
#include "bringup/encoder_crossing.hpp"
#include "bringup/fixed_point.hpp"
#include "bringup/rotation_scale.hpp"
#include "bringup/start_button_check.hpp"
#include "bringup/stopping_distance.hpp"
#include "bringup/tape_threshold.hpp"

extern "C" {
#include "core/sensor/reflectance.h"
}
#include "sim/world.hpp"

using namespace ronny::bringup;

namespace {

int onlyValueOf(const StepOutcome &outcome)
{
    EXPECT_TRUE(outcome.passed) << outcome.reason;
    EXPECT_EQ(outcome.fields.size(), 1u) << outcome.reason;
    return outcome.fields.empty() ? -1 : outcome.fields[0].value;
}

} // namespace

TEST(FixedPoint, RoundsHalfAwayFromZero)
{
    EXPECT_EQ(roundedRatio(3, 2), 2);
    EXPECT_EQ(roundedRatio(-3, 2), -2);
    EXPECT_EQ(roundedRatio(5, 4), 1);
    EXPECT_EQ(roundedRatio(7, -4), -2);
    EXPECT_EQ(roundedRatio(2, 3), 1);
    EXPECT_EQ(roundedRatio(1, 3), 0);
}

// The rotation step's two fields: the sensor unit's rotation_per_tick first,
// then the control unit's rotation_units_per_degree.
std::pair<int, int> rotationFieldsOf(const StepOutcome &outcome)
{
    EXPECT_TRUE(outcome.passed) << outcome.reason;
    EXPECT_EQ(outcome.fields.size(), 2u) << outcome.reason;
    if (outcome.fields.size() != 2)
        return {-1, -1};
    EXPECT_EQ(outcome.fields[0].ref, (FieldRef{CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK}));
    EXPECT_EQ(outcome.fields[1].ref, (FieldRef{CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE}));
    return {outcome.fields[0].value, outcome.fields[1].value};
}

// The 2015-measured robot turns 0.857 degree per nominal unit: two full
// turns (720 degrees) are 720 / 0.857 = 840.1 units at the default 165,
// which the odometry reports as 840. rotation_per_tick = 165 x 720 / 840 =
// 141.43 -> 141 (the truth, 165 x 0.857, is 141.4); the control unit then
// gets 141 / 141.43 units per true degree: 256 x 141 x 840 / (165 x 720) =
// 255.22 -> 255.
TEST(RotationScale, TwoTurnsOfThe2015RobotGive141PerTickAnd255)
{
    const StepOutcome outcome = rotationScaleOutcome(840, 720, 165);
    EXPECT_EQ(rotationFieldsOf(outcome), std::make_pair(141, 255));
    EXPECT_NE(outcome.reason.find("rotation_per_tick 141"), std::string::npos) << outcome.reason;
}

TEST(RotationScale, TheNominalRobotKeepsOneUnitPerDegree)
{
    EXPECT_EQ(rotationFieldsOf(rotationScaleOutcome(1080, 1080, 165)), std::make_pair(165, 256));
    // A right turn counts negative; the person enters the angle.
    EXPECT_EQ(rotationFieldsOf(rotationScaleOutcome(-1080, 1080, 165)), std::make_pair(165, 256));
}

// A robot calibrated before reports true degrees: the step keeps its
// rotation_per_tick and puts the control unit back to one unit per degree.
TEST(RotationScale, ARobotCalibratedBeforeKeepsItsTurnPerTick)
{
    EXPECT_EQ(rotationFieldsOf(rotationScaleOutcome(720, 720, 141)), std::make_pair(141, 256));
    // 3 degrees short in 720 at 141: 141 x 720 / 717 = 141.59 -> 142, and
    // 256 x 142 x 717 / (141 x 720) = 256.74 -> 257.
    EXPECT_EQ(rotationFieldsOf(rotationScaleOutcome(717, 720, 141)), std::make_pair(142, 257));
}

TEST(RotationScale, TooLittleTurningOrOutOfRangeFails)
{
    EXPECT_FALSE(rotationScaleOutcome(840, 90, 165).passed);
    EXPECT_FALSE(rotationScaleOutcome(100, 360, 165).passed);
    // 165 x 360 / 1000 = 59: below half the nominal turn per tick (83).
    const StepOutcome tooMany = rotationScaleOutcome(1000, 360, 165);
    EXPECT_FALSE(tooMany.passed);
    EXPECT_NE(tooMany.reason.find("outside 83 .. 330"), std::string::npos) << tooMany.reason;
    EXPECT_TRUE(tooMany.fields.empty());
}

// Wheels 5 % larger than the drawing: 1050 mm on the tape for 1000 mm
// reported; 90 x 1050 / 1000 = 94.5 -> 95.
TEST(DistanceScale, LargerWheelsGiveALargerDistancePerTick)
{
    const StepOutcome outcome = distanceScaleOutcome(1000, 1050, 90);
    EXPECT_EQ(onlyValueOf(outcome), 95);
    EXPECT_EQ(outcome.fields[0].ref, (FieldRef{CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK}));
    // Measured again with 95 in use: 1000 mm reported for 1000 on the tape.
    EXPECT_EQ(onlyValueOf(distanceScaleOutcome(1000, 1000, 95)), 95);
}

TEST(DistanceScale, AShortDriveOrAnAbsurdRatioFails)
{
    EXPECT_FALSE(distanceScaleOutcome(200, 200, 90).passed);
    EXPECT_FALSE(distanceScaleOutcome(1000, 0, 90).passed);
    EXPECT_FALSE(distanceScaleOutcome(1000, 3000, 90).passed); // 270 > 250
}

TEST(EncoderCrossing, ALeftCurveMustCountAsALeftTurn)
{
    EXPECT_EQ(onlyValueOf(encoderCrossingOutcome(300, 40, 1)), 1);
    EXPECT_EQ(onlyValueOf(encoderCrossingOutcome(300, -40, 1)), 0);
    EXPECT_EQ(onlyValueOf(encoderCrossingOutcome(300, -40, 0)), 1);
    const StepOutcome backward = encoderCrossingOutcome(-300, 40, 1);
    EXPECT_FALSE(backward.passed);
    EXPECT_NE(backward.reason.find("B channel"), std::string::npos);
    EXPECT_FALSE(encoderCrossingOutcome(30, 40, 1).passed);
    EXPECT_FALSE(encoderCrossingOutcome(300, 5, 1).passed);
}

// The simulator's floor and tape (sim/world.hpp, fractions of 5 V) as the
// sensor unit's 8-bit readings: 25 and 204. 128 x 179 / 230 = 99.6 -> 100;
// the firmware's reference from the floor is then halfway, 114 of 25..204.
TEST(TapeThreshold, TheReferenceLandsHalfwayBetweenFloorAndTape)
{
    const int floor = static_cast<int>(ronny::sim::kFloorReflectanceVolts * 255);
    const int tape = static_cast<int>(ronny::sim::kTapeReflectanceVolts * 255);
    ASSERT_EQ(floor, 25);
    ASSERT_EQ(tape, 204);
    const int threshold = onlyValueOf(tapeThresholdOutcome(tape, floor));
    EXPECT_EQ(threshold, 100);
    const int reference = reflectance_reference_for(static_cast<uint8_t>(floor), static_cast<uint8_t>(threshold));
    EXPECT_EQ(reference, 114);
    EXPECT_LE(std::abs(2 * reference - (floor + tape)), 2);
    EXPECT_FALSE(tapeThresholdOutcome(40, 25).passed);
}

// Relays 200 ms apart at 40 mm each (200 mm/s); the stop at 500 ms falls
// in the relay of 600 ms, of whose 30 mm the 100 ms before the stop are
// 20: the robot rolled 10 + 5 = 15 mm after it. It stands once 600 ms
// pass without a relay (the communication unit relays no empty sums).
TEST(StoppingDistance, TakesOffTheTravelBeforeTheStop)
{
    StoppingDistance stop;
    stop.onOdometry(0, 40);
    stop.onOdometry(200'000, 40);
    stop.onOdometry(400'000, 40);
    EXPECT_EQ(stop.speedMmPerS(), 200);
    stop.onStop(500'000);
    stop.onOdometry(600'000, 30);
    stop.onOdometry(800'000, 5);
    stop.onTime(1'399'999);
    EXPECT_FALSE(stop.stoppingMm().has_value());
    stop.onTime(1'400'000);
    ASSERT_TRUE(stop.settled());
    stop.onOdometry(1'500'000, 7); // after the stop: another drive
    EXPECT_EQ(stop.stoppingMm(), 15);
    EXPECT_EQ(stop.stoppingMm(), 15);
}

// The sensor unit's own reports come many to a chunk, so to one time: they
// count as one sample. 30 mm per 100 ms is 300 mm/s; the stop 50 ms after
// the last sample takes 15 of the next sample's 20 mm: 5 + 4 after it.
TEST(StoppingDistance, ReportsOfOneTimeAreOneSample)
{
    StoppingDistance stop;
    for (uint64_t timeUs : {0u, 100'000u, 200'000u, 300'000u})
        for (int report = 0; report < 10; ++report)
            stop.onOdometry(timeUs, 3);
    EXPECT_EQ(stop.speedMmPerS(), 300);
    stop.onStop(350'000);
    stop.onOdometry(400'000, 20);
    stop.onOdometry(450'000, 4);
    stop.onTime(1'100'000);
    EXPECT_EQ(stop.stoppingMm(), 9);
}

// From PWM 140 with the default 6 mm per 100 PWM the speed's share is
// 140 x 6 / 100 = 8 mm (truncated, as the firmware does), and the
// odometry's step 5 ticks of 2 x 90 / 256 mm = 3.5 -> 4 mm: 30 mm of
// stopping give a lead of 30 - 8 + 4 = 26; with distance_per_tick 90 -> 95
// the 30 mm were 30 x 95 / 90 = 31.7 -> 32 true mm and the step
// 3.7 -> 4 mm, a lead of 28. A stop exactly the share gives the default, 4.
TEST(BrakeLead, IsTheStoppingDistanceLessTheSpeedsShare)
{
    ASSERT_EQ(manualDrivePwm(), 140);
    const StepOutcome outcome = brakeLeadOutcome(30, 6, 90, 90);
    EXPECT_EQ(onlyValueOf(outcome), 26);
    EXPECT_EQ(outcome.fields[0].ref, (FieldRef{CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_LEAD_MM}));
    EXPECT_EQ(onlyValueOf(brakeLeadOutcome(30, 6, 90, 95)), 28);
    EXPECT_EQ(onlyValueOf(brakeLeadOutcome(8, 6, 90, 90)), 4);
    EXPECT_EQ(onlyValueOf(brakeLeadOutcome(2, 6, 90, 90)), 4); // shorter than the share: the step alone
    EXPECT_FALSE(brakeLeadOutcome(300, 6, 90, 90).passed);   // more than half a square
}

TEST(StartButtonCheck, APressAfterTheQuietWindowKeepsTheLevel)
{
    StartButtonCheck check(0);
    EXPECT_FALSE(check.outcome().passed);
    check.onAutonomousMode(0); // before manual: not yet the sequence
    EXPECT_EQ(check.stage(), StartButtonCheck::Stage::SwitchToManual);
    check.onManualMode();
    check.onAutonomousMode(1'000'000);
    EXPECT_EQ(check.stage(), StartButtonCheck::Stage::HandsOff);
    check.onMissionPhase(RONNY_PHASE_IDLE, 1'500'000);
    check.onTime(3'000'000);
    EXPECT_EQ(check.stage(), StartButtonCheck::Stage::PressStart);
    EXPECT_FALSE(check.outcome().passed);
    check.onMissionPhase(RONNY_PHASE_ENTER_MAZE, 4'000'000);
    EXPECT_EQ(onlyValueOf(check.outcome()), 0);
}

TEST(StartButtonCheck, AStartWithoutAPressFlipsTheLevel)
{
    StartButtonCheck check(0);
    check.onManualMode();
    check.onAutonomousMode(1'000'000);
    check.onMissionPhase(RONNY_PHASE_ENTER_MAZE, 1'100'000);
    const StepOutcome outcome = check.outcome();
    EXPECT_EQ(onlyValueOf(outcome), 1);
    EXPECT_EQ(outcome.fields[0].ref, (FieldRef{CalUnit::Control, RONNY_CONTROL_CAL_START_PRESSED_LEVEL}));
}
