// The paced write and read-back against the simulated robot's real firmware
// cores: what the robot holds afterwards is what was written, and a value
// the firmware refuses comes back as a mismatch with its status.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "sim/maze_load.hpp"
#include "tests/bringup/simulated_transfer.hpp"

using namespace ronny::bringup;
using ronny::bringup::testing::runReadOnSimulation;
using ronny::bringup::testing::runWriteOnSimulation;

namespace {

ronny::sim::Maze transferTestMaze()
{
    std::vector<std::string> problems;
    auto maze = ronny::sim::loadValidMaze(RONNY_MAZE_DIR "/01-straight.txt", problems);
    if (!maze)
        throw std::runtime_error("the bundled maze 01-straight does not load");
    return *maze;
}

CalibrationSet bringupLikeCalibration()
{
    CalibrationSet set = CalibrationSet::defaults();
    set.set(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 299);
    set.set(CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_LEAD_MM, 9);
    set.set(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK, 95);
    set.set(CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD, 100);
    set.set(CalUnit::Sensor, RONNY_SENSOR_CAL_IR_FRONT_OFFSET, -17);
    set.set(CalUnit::Sensor, RONNY_SENSOR_CAL_IR_FRONT_SCALE, 1100);
    return set;
}

} // namespace

TEST(CalibrationTransfer, AFreshSimulatedRobotReadsAsTheDefaults)
{
    ronny::sim::Simulation simulation(transferTestMaze());
    CalibrationRead read;
    const double seconds = runReadOnSimulation(simulation, read);
    ASSERT_TRUE(read.complete()) << read.failure();
    EXPECT_EQ(read.values(), CalibrationSet::defaults());
    EXPECT_EQ(read.blockStatus(CalUnit::Control), RONNY_CALIBRATION_OK);
    std::printf("reading both blocks (%d + %d fields) took %.2f simulated s\n", fieldCount(CalUnit::Control),
                fieldCount(CalUnit::Sensor), seconds);
}

TEST(CalibrationTransfer, WhatIsWrittenIsWhatTheRobotHolds)
{
    ronny::sim::Simulation simulation(transferTestMaze());
    const CalibrationSet wanted = bringupLikeCalibration();
    CalibrationWrite write(wanted);
    EXPECT_EQ(write.fieldTotal(), fieldCount(CalUnit::Control) + fieldCount(CalUnit::Sensor));
    const double writeSeconds = runWriteOnSimulation(simulation, write);
    ASSERT_TRUE(write.finished());
    for (const auto &mismatch : write.mismatches())
        ADD_FAILURE() << describe(mismatch);
    EXPECT_EQ(write.answered(), wanted);

    CalibrationRead read;
    runReadOnSimulation(simulation, read);
    ASSERT_TRUE(read.complete()) << read.failure();
    EXPECT_EQ(read.values(), wanted);
    EXPECT_TRUE(compareCalibration(wanted, read.values()).empty());
    std::printf("writing %d fields with a read-back each took %.2f simulated s\n", write.fieldTotal(), writeSeconds);
}

TEST(CalibrationTransfer, ARefusedValueIsAMismatchWithItsStatus)
{
    ronny::sim::Simulation simulation(transferTestMaze());
    CalibrationSet wanted;
    wanted.set(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK, 20); // below 30
    wanted.set(CalUnit::Control, RONNY_CONTROL_CAL_MOTOR_TRIM, 6);
    CalibrationWrite write(wanted);
    runWriteOnSimulation(simulation, write);
    ASSERT_TRUE(write.finished());
    ASSERT_EQ(write.mismatches().size(), 1u);
    const FieldMismatch &mismatch = write.mismatches()[0];
    EXPECT_EQ(mismatch.status, RONNY_CALIBRATION_REJECTED);
    EXPECT_EQ(mismatch.got, 90);
    EXPECT_EQ(describe(mismatch), "sensor.distance_per_tick: wanted 20, the robot holds 90 (rejected)");
    EXPECT_EQ(write.answered().value(CalUnit::Control, RONNY_CONTROL_CAL_MOTOR_TRIM), 6);
}

TEST(CalibrationTransfer, ARobotThatNeverAnswersEndsWithTheReason)
{
    CalibrationRead read;
    for (int attempt = 0; attempt < kTransferAttempts; ++attempt) {
        EXPECT_TRUE(read.nextFrame().has_value());
        EXPECT_FALSE(read.nextFrame().has_value()); // one request at a time
        read.onTimeout();
    }
    EXPECT_TRUE(read.finished());
    EXPECT_FALSE(read.complete());
    EXPECT_EQ(read.failure(), "the control unit did not answer every field (3 requests)");

    CalibrationSet two;
    two.set(CalUnit::Control, RONNY_CONTROL_CAL_MOTOR_TRIM, 4);
    two.set(CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD, 100);
    CalibrationWrite write(two);
    for (int attempt = 0; attempt < kTransferAttempts; ++attempt) {
        ASSERT_TRUE(write.nextFrame().has_value());
        write.onTimeout();
    }
    EXPECT_TRUE(write.finished());
    EXPECT_FALSE(write.nextFrame().has_value()); // the second is not tried
    ASSERT_EQ(write.mismatches().size(), 2u);
    EXPECT_EQ(describe(write.mismatches()[0]), "control.motor_trim: wanted 4, the robot did not answer");
    EXPECT_EQ(describe(write.mismatches()[1]), "sensor.tape_threshold: wanted 100, the robot did not answer");
}
