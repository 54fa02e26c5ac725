// Robot profile files (docs/robot-profiles.md): the bundled ones, and every
// kind of bad input told with its line, never a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/robot_profile_argument.hpp"
#include "sim/robot_profile_file.hpp"

using namespace ronny::sim;

namespace {

std::string bundledProfile(const std::string &name) { return std::string(RONNY_ROBOT_DIR) + "/" + name + ".txt"; }

// The one problem of a text, as "LINE: message".
std::string onlyProblem(const std::string &text)
{
    const ProfileReadResult read = parseRobotProfile(text);
    EXPECT_FALSE(read.profile) << text;
    if (read.problems.size() != 1)
        return "expected one problem, got " + std::to_string(read.problems.size());
    return std::to_string(read.problems[0].line) + ": " + read.problems[0].message;
}

} // namespace

TEST(RobotProfileFile, TheBundledNominalProfileIsTheDefaultRobot)
{
    const ProfileReadResult read = readRobotProfileFile(bundledProfile("nominal"));
    ASSERT_TRUE(read.profile) << describe(read.problems.front(), "nominal.txt");
    const RobotProfile &nominal = *read.profile;
    const RobotProfile defaults;
    EXPECT_EQ(nominal.name, "nominal");
    EXPECT_EQ(nominal.degreesPerRotationUnit, defaults.degreesPerRotationUnit);
    EXPECT_EQ(nominal.motorLagS, defaults.motorLagS);
    EXPECT_EQ(nominal.motorMismatch, defaults.motorMismatch);
    EXPECT_EQ(nominal.mmPerTick, defaults.mmPerTick);
    for (size_t i = 0; i < nominal.irSpread.size(); ++i) {
        EXPECT_EQ(nominal.irSpread[i].offsetMm, 0.0);
        EXPECT_EQ(nominal.irSpread[i].scale, 1.0);
    }
    EXPECT_EQ(nominal.rightFrontOnAdc3, defaults.rightFrontOnAdc3);
    EXPECT_EQ(nominal.encodersCrossed, defaults.encodersCrossed);
    EXPECT_EQ(nominal.startPressedHigh, defaults.startPressedHigh);
    // The nominal robot's derived track is the one the firmware's odometry implies.
    EXPECT_EQ(nominal.wheelTrackMm(), kWheelTrackMm);
}

TEST(RobotProfileFile, The2015MeasuredProfileTurnsShortAndCoastsLess)
{
    const ProfileReadResult read = readRobotProfileFile(bundledProfile("2015-measured"));
    ASSERT_TRUE(read.profile) << describe(read.problems.front(), "2015-measured.txt");
    EXPECT_EQ(read.profile->name, "2015-measured");
    EXPECT_NEAR(read.profile->degreesPerRotationUnit, 90.0 / 105.0, 0.001); // 85 r + c = 90, 190 r + c = 180
    EXPECT_NEAR(read.profile->motorLagS, 0.030, 1e-12);
    EXPECT_NEAR(read.profile->wheelTrackMm(), 72.9, 0.05);
}

TEST(RobotProfileFile, KeysLeftOutKeepTheNominalValuesAndCommentsAreSkipped)
{
    const ProfileReadResult read = parseRobotProfile("; a robot\n\n  motor_lag_ms 55 ; slow motors\r\nencoders straight\n");
    ASSERT_TRUE(read.profile);
    EXPECT_NEAR(read.profile->motorLagS, 0.055, 1e-12);
    EXPECT_FALSE(read.profile->encodersCrossed);
    EXPECT_EQ(read.profile->degreesPerRotationUnit, 1.0);
    EXPECT_EQ(read.profile->name, "nominal");
}

TEST(RobotProfileFile, EachKindOfBadLineIsToldWithItsLine)
{
    EXPECT_EQ(onlyProblem("; x\nwheel_size 3\n"), "2: unknown key \"wheel_size\" (docs/robot-profiles.md lists the keys)");
    EXPECT_EQ(onlyProblem("motor_lag_ms 30\nmotor_lag_ms 40\n"), "2: motor_lag_ms is given twice");
    EXPECT_EQ(onlyProblem("degrees_per_rotation_unit 0,86\n"),
              "1: degrees_per_rotation_unit must be a number, not \"0,86\"");
    EXPECT_EQ(onlyProblem("\n\ndegrees_per_rotation_unit 8.6\n"), "3: degrees_per_rotation_unit 8.6 is outside 0.5 .. 2");
    EXPECT_EQ(onlyProblem("motor_lag_ms nan\n"), "1: motor_lag_ms must be a number, not \"nan\"");
    EXPECT_EQ(onlyProblem("mm_per_tick 0.7\n"), "1: mm_per_tick takes 2 values: mm_per_tick LEFT_MM RIGHT_MM");
    EXPECT_EQ(onlyProblem("motor_mismatch\n"), "1: motor_mismatch takes 1 value: motor_mismatch FRACTION");
    EXPECT_EQ(onlyProblem("encoders twisted\n"), "1: encoders is straight|crossed, not \"twisted\"");
    EXPECT_EQ(onlyProblem("right_front_adc 4\n"), "1: right_front_adc is 2|3, not \"4\"");
    EXPECT_EQ(onlyProblem("start_button_pressed 0\n"), "1: start_button_pressed is low|high, not \"0\"");
    EXPECT_EQ(onlyProblem("ir_spread left_middle 0 1\n"),
              "1: no IR sensor \"left_middle\" (left_rear, left_front, right_front, right_rear or front)");
    EXPECT_EQ(onlyProblem("ir_spread front 0 1\nir_spread front 5 1\n"), "2: ir_spread front is given twice");
    EXPECT_EQ(onlyProblem("ir_spread front 0 3\n"), "1: the scale 3 is outside 0.5 .. 2");
    EXPECT_EQ(onlyProblem("ir_spread front 0\n"), "1: ir_spread takes 3 values: ir_spread SENSOR OFFSET_MM SCALE");
    const char withNul[] = "motor_lag_ms 40\nname\0x\n";
    EXPECT_EQ(onlyProblem(std::string(withNul, sizeof withNul - 1)), "2: a NUL byte: this is not a text file");
}

TEST(RobotProfileFile, EveryBadLineIsListedNotOnlyTheFirst)
{
    const ProfileReadResult read = parseRobotProfile("motor_lag_ms -1\nname ok\nencoders maybe\n");
    EXPECT_FALSE(read.profile);
    ASSERT_EQ(read.problems.size(), 2u);
    EXPECT_EQ(read.problems[0].line, 1);
    EXPECT_EQ(read.problems[1].line, 3);
    EXPECT_EQ(describe(read.problems[1], "robot.txt"), "robot.txt:3: encoders is straight|crossed, not \"maybe\"");
}

TEST(RobotProfileFile, AnEmptyOrWrongFileIsRefusedWithTheReason)
{
    EXPECT_EQ(onlyProblem(""), "0: no profile key in the file (docs/robot-profiles.md lists the keys)");
    EXPECT_EQ(onlyProblem("; only a comment\n"), "0: no profile key in the file (docs/robot-profiles.md lists the keys)");

    const auto folder = std::filesystem::temp_directory_path() / "ronny-profile-test";
    std::filesystem::create_directories(folder);
    const ProfileReadResult missing = readRobotProfileFile((folder / "none.txt").string());
    ASSERT_EQ(missing.problems.size(), 1u);
    EXPECT_EQ(missing.problems[0].message, "cannot open the file: No such file or directory");
    const ProfileReadResult directory = readRobotProfileFile(folder.string());
    ASSERT_EQ(directory.problems.size(), 1u);
    EXPECT_EQ(directory.problems[0].message, "cannot read the file: Is a directory");
    const auto big = folder / "big.txt";
    std::ofstream(big) << std::string(kMaxProfileFileBytes + 10, ';');
    const ProfileReadResult large = readRobotProfileFile(big.string());
    ASSERT_EQ(large.problems.size(), 1u);
    EXPECT_EQ(large.problems[0].message, "the file is larger than 16384 bytes, the limit for a robot profile");
    std::filesystem::remove_all(folder);
}

TEST(RobotProfileArgument, ABundledNameOrAPathNamesTheFile)
{
    EXPECT_EQ(robotProfilePath("2015-measured", "/data/robots"), "/data/robots/2015-measured.txt");
    EXPECT_EQ(robotProfilePath("my-robot.txt", "/data/robots"), "my-robot.txt");
    EXPECT_EQ(robotProfilePath("robots/nominal", "/data/robots"), "robots/nominal");
    EXPECT_EQ(bundledRobotProfiles(RONNY_ROBOT_DIR), (std::vector<std::string>{"2015-measured", "nominal"}));
    const auto measured = loadRobotProfileArgument("2015-measured", RONNY_ROBOT_DIR);
    ASSERT_TRUE(measured);
    EXPECT_EQ(measured->name, "2015-measured");
    EXPECT_FALSE(loadRobotProfileArgument("no-such-robot", RONNY_ROBOT_DIR, "test: "));
}
