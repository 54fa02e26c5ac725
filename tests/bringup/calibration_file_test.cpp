// Calibration files on disk: written, read back the same, and every bad line
// named with its file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bringup/calibration_file.hpp"

using namespace ronny::bringup;

namespace {

std::filesystem::path calibrationScratchFolder()
{
    const auto folder = std::filesystem::temp_directory_path() /
                        ("ronny-bringup-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::vector<std::string> describedProblems(const CalibrationReadResult &result, const std::string &name)
{
    std::vector<std::string> lines;
    for (const auto &problem : result.problems)
        lines.push_back(describe(problem, name));
    return lines;
}

} // namespace

TEST(CalibrationFile, AWrittenFileReadsBackTheSame)
{
    const auto folder = calibrationScratchFolder();
    CalibrationFile file{"2015-measured", CalibrationSet::defaults()};
    file.values.set(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE, 299);
    file.values.set(CalUnit::Sensor, RONNY_SENSOR_CAL_IR_FRONT_OFFSET, -17);
    const std::string path = (folder / "robot.calibration").string();
    std::string why;
    ASSERT_TRUE(writeCalibrationFile(path, file, &why)) << why;
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));

    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("ronny_calibration 1\n"), std::string::npos);
    EXPECT_NE(text.find("\ncontrol.rotation_units_per_degree 299\n"), std::string::npos);
    EXPECT_NE(text.find("\nsensor.ir_front_offset -17\n"), std::string::npos);
    EXPECT_NE(text.find("\nrobot 2015-measured\n"), std::string::npos);

    const CalibrationReadResult read = readCalibrationFile(path);
    ASSERT_TRUE(read.file) << (read.problems.empty() ? "" : read.problems[0].message);
    EXPECT_EQ(read.file->robot, "2015-measured");
    EXPECT_EQ(read.file->values, file.values);
    EXPECT_TRUE(read.file->values.complete());
    std::filesystem::remove_all(folder);
}

TEST(CalibrationFile, AFileMayHoldSomeFields)
{
    const auto read = parseCalibration("; only the turn\nronny_calibration 1\n\ncontrol.rotation_units_per_degree 299 ; measured\n");
    ASSERT_TRUE(read.file);
    EXPECT_EQ(read.file->values.value(CalUnit::Control, RONNY_CONTROL_CAL_ROTATION_UNITS_PER_DEGREE), 299);
    EXPECT_FALSE(read.file->values.value(CalUnit::Control, RONNY_CONTROL_CAL_MOTOR_TRIM).has_value());
    EXPECT_FALSE(read.file->values.complete());
    EXPECT_TRUE(read.file->robot.empty());
}

TEST(CalibrationFile, EveryBadLineIsNamed)
{
    const std::string text = "ronny_calibration 1\n"
                             "control.rotation_units_per_degree 1000\n"
                             "sensor.distance_per_tick fast\n"
                             "sensor.wheel_size 3\n"
                             "motor.trim 4\n"
                             "control.motor_trim 4\n"
                             "control.motor_trim 5\n"
                             "sensor.tape_threshold 1 2\n"
                             "robot a b\n";
    const auto read = parseCalibration(text);
    EXPECT_FALSE(read.file);
    const std::vector<std::string> expected = {
        "cal.txt:2: control.rotation_units_per_degree 1000 is outside 128 .. 512",
        "cal.txt:3: sensor.distance_per_tick must be a whole number, not \"fast\"",
        "cal.txt:4: the sensor unit has no calibration field \"wheel_size\"",
        "cal.txt:5: \"motor.trim\" is neither control.FIELD nor sensor.FIELD",
        "cal.txt:7: control.motor_trim is given twice",
        "cal.txt:8: sensor.tape_threshold takes one value: sensor.tape_threshold NUMBER",
        "cal.txt:9: robot takes one word: robot NAME",
    };
    EXPECT_EQ(describedProblems(read, "cal.txt"), expected);
}

TEST(CalibrationFile, TheVersionComesFirstAndMustBeKnown)
{
    EXPECT_EQ(describedProblems(parseCalibration("ronny_calibration 2\ncontrol.motor_trim 4\n"), "c"),
              std::vector<std::string>{"c:1: version 2 is not known (this program reads version 1)"});
    EXPECT_EQ(describedProblems(parseCalibration("; a maze?\n#####\n#   #\n"), "c"),
              std::vector<std::string>{"c:2: a calibration file starts with \"ronny_calibration 1\""});
    EXPECT_EQ(describedProblems(parseCalibration("; nothing\n\n"), "c"),
              std::vector<std::string>{"c: the file is empty: a calibration file starts with \"ronny_calibration 1\""});
}

TEST(CalibrationFile, WrongFilesAreRefusedWithTheReason)
{
    const auto folder = calibrationScratchFolder();
    auto result = readCalibrationFile(folder.string());
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_FALSE(result.file);

    const auto big = folder / "big.calibration";
    std::ofstream(big) << "ronny_calibration 1\n" << std::string(kMaxCalibrationFileBytes, ';');
    result = readCalibrationFile(big.string());
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_NE(result.problems[0].message.find("larger than 16384 bytes"), std::string::npos)
        << result.problems[0].message;

    result = readCalibrationFile((folder / "missing.calibration").string());
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_NE(result.problems[0].message.find("No such file"), std::string::npos) << result.problems[0].message;

    std::string why;
    EXPECT_FALSE(writeCalibrationFile((folder / "no-folder" / "x.calibration").string(),
                                      {"", CalibrationSet::defaults()}, &why));
    EXPECT_NE(why.find("cannot write"), std::string::npos) << why;
    std::filesystem::remove_all(folder);
}
