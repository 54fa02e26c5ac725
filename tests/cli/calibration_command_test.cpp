// `ronny calibration` against the simulated robot of `ronny sim --pty`
// through a real pseudo-terminal: what it prints and saves is the robot's
// calibration (the firmware's defaults on a fresh robot), a file written
// with --write is what the robot holds afterwards, and a robot that does not
// answer or a bad file ends with the reason and a non-zero status.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "bringup/calibration_file.hpp"
#include "tests/support/process_runner.hpp"

using ronny::bringup::CalibrationSet;
using ronny::bringup::CalUnit;
using ronny::test::BackgroundProcess;
using ronny::test::runProcess;

namespace {

const std::string kCalibrationWork = RONNY_CLI_WORK_DIR;

// `ronny sim --pty` in manual mode; its terminal's path.
std::string startCalibrationRobot(BackgroundProcess &sim)
{
    const std::string path = sim.readLine(std::chrono::seconds(10));
    EXPECT_EQ(path.rfind("/dev/", 0), 0u) << "first line: " << path;
    return path;
}

std::vector<std::string> simulatedRobotCommand()
{
    return {RONNY_CLI_PATH, "sim", "--maze", RONNY_MAZES_DIR "/01-straight.txt", "--mode", "manual", "--pty"};
}

} // namespace

TEST(CalibrationCommand, PrintsAndSavesTheRobotsCalibration)
{
    BackgroundProcess sim(simulatedRobotCommand());
    ASSERT_TRUE(sim.started());
    const std::string port = startCalibrationRobot(sim);
    const std::string saved = kCalibrationWork + "/calibration-read.calibration";
    std::remove(saved.c_str());
    const auto result = runProcess({RONNY_CLI_PATH, "calibration", "--port", port, "--save", saved});
    ASSERT_EQ(result.exitStatus, 0) << result.err;
    EXPECT_NE(result.out.find("; the control unit's block: ok\n; the sensor unit's block: ok\n"),
              std::string::npos)
        << result.out;
    const auto printed = ronny::bringup::parseCalibration(result.out);
    ASSERT_TRUE(printed.file) << result.out;
    EXPECT_EQ(printed.file->values, CalibrationSet::defaults());
    const auto file = ronny::bringup::readCalibrationFile(saved);
    ASSERT_TRUE(file.file);
    EXPECT_EQ(file.file->values, CalibrationSet::defaults());
    EXPECT_EQ(sim.stop(), 0);
}

TEST(CalibrationCommand, AWrittenFileIsWhatTheRobotHolds)
{
    BackgroundProcess sim(simulatedRobotCommand());
    ASSERT_TRUE(sim.started());
    const std::string port = startCalibrationRobot(sim);
    const std::string wanted = kCalibrationWork + "/calibration-write.calibration";
    ronny::test::writeFile(wanted, "ronny_calibration 1\n"
                                   "control.rotation_units_per_degree 299 ; 2015-measured\n"
                                   "sensor.tape_threshold 100\n");
    const auto written = runProcess({RONNY_CLI_PATH, "calibration", "--port", port, "--write", wanted});
    ASSERT_EQ(written.exitStatus, 0) << written.err;
    EXPECT_EQ(written.out, "wrote 2 fields of " + wanted + "; the robot holds every one\n");

    const auto read = runProcess({RONNY_CLI_PATH, "calibration", "--port", port});
    ASSERT_EQ(read.exitStatus, 0) << read.err;
    const auto printed = ronny::bringup::parseCalibration(read.out);
    ASSERT_TRUE(printed.file);
    CalibrationSet expected = CalibrationSet::defaults();
    expected.set(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 299);
    expected.set(CalUnit::Sensor, RONNY_SENSOR_CAL_TAPE_THRESHOLD, 100);
    EXPECT_EQ(printed.file->values, expected);
    EXPECT_EQ(sim.stop(), 0);
}

TEST(CalibrationCommand, ARobotThatDoesNotAnswerIsAMismatch)
{
    // A terminal nobody serves: what is written goes nowhere.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master, 0);
    ASSERT_EQ(::grantpt(master), 0);
    ASSERT_EQ(::unlockpt(master), 0);
    const std::string port = ::ptsname(master);
    const std::string wanted = kCalibrationWork + "/calibration-unanswered.calibration";
    ronny::test::writeFile(wanted, "ronny_calibration 1\ncontrol.motor_trim 6\nsensor.tape_threshold 100\n");
    const auto result = runProcess({RONNY_CLI_PATH, "calibration", "--port", port, "--write", wanted});
    ::close(master);
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_EQ(result.err, "ronny calibration: control.motor_trim: wanted 6, the robot did not answer\n"
                                 "ronny calibration: sensor.tape_threshold: wanted 100, the robot did not answer\n");
}

TEST(CalibrationCommand, BadFilesAndArgumentsAreRefusedWithTheReason)
{
    const std::string bad = kCalibrationWork + "/calibration-bad.calibration";
    ronny::test::writeFile(bad, "ronny_calibration 1\ncontrol.motor_trim 900\nsensor.speed 3\n");
    auto result = runProcess({RONNY_CLI_PATH, "calibration", "--port", "/dev/null", "--write", bad});
    EXPECT_EQ(result.exitStatus, 2);
    EXPECT_EQ(result.err, bad + ":2: control.motor_trim 900 is outside -128 .. 127\n" + bad +
                                     ":3: the sensor unit has no calibration field \"speed\"\n");

    result = runProcess({RONNY_CLI_PATH, "calibration"});
    EXPECT_EQ(result.exitStatus, 2);
    EXPECT_EQ(result.err.rfind("ronny calibration: --port PATH is missing\n", 0), 0u) << result.err;

    result = runProcess({RONNY_CLI_PATH, "calibration", "--port", kCalibrationWork + "/no-such-port"});
    EXPECT_EQ(result.exitStatus, 1);
    EXPECT_EQ(result.err,
              "ronny calibration: cannot open " + kCalibrationWork + "/no-such-port: No such file or directory\n");
}
