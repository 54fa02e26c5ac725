// The 2015-measured robot on the emulated chips, calibrated as a station
// calibrates it (tests/support/robot_calibration: 0xCD and 0xD2 over the
// PC's serial line at power-on, one at a time, each read back from the
// emulated EEPROM before the next),
// then a whole mission judged as `ronny mission` judges it: completed by a
// shortest path, no collision. Two mazes (the simulator runs all 13:
// tests/firmware/sim/calibrated_robot_mission_test.cpp); a release build's
// test, as the other long emulated missions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "emu/emulated_mission.hpp"
#include "tests/firmware/emu/emu_test_support.hpp"
#include "tests/support/robot_calibration.hpp"
#include "tests/support/sanitized_build.hpp"

namespace ronny::emu::test {
namespace {

void expectCalibratedMission(const std::string &maze)
{
    SCOPED_TRACE(maze);
    const sim::RobotProfile measured = ronny::test::loadRobotProfile(std::string(RONNY_EMU_ROBOT_DIR) + "/2015-measured.txt");
    const std::vector<ronny::test::CalibrationWrite> writes = ronny::test::trueCalibration(measured);
    EmulatorOptions options;
    options.world.robot = measured;
    ronny::test::PacedCalibration calibration(writes);
    const EmulatedMissionRun run = runEmulatedMission(loadTestMaze(maze), projectImages(), options, [&](EmulatedRobot &robot) {
        const std::vector<uint8_t> frames = calibration.step(robot.pcRead());
        robot.pcWrite(frames.data(), frames.size());
    });
    ASSERT_FALSE(run.crash) << run.crash->describe();
    EXPECT_TRUE(calibration.done());
    EXPECT_EQ(calibration.readBacks().unconfirmed(writes), "");
    const sim::MissionReport &r = run.report;
    EXPECT_TRUE(r.completed);
    EXPECT_TRUE(r.shortestPathCorrect) << r.rescuePathSquares << " squares driven, " << r.optimalPathSquares << " optimal";
    EXPECT_EQ(r.collisions, 0);
    EXPECT_TRUE(r.success()) << sim::missionReportJson(r);
    std::printf("%s on the emulated chips, calibrated: %s, shortest %d, collisions %d, explored %d of %d, %.1f s\n",
                maze.c_str(), r.success() ? "completed" : "FAILED", r.shortestPathCorrect, r.collisions,
                r.squaresExplored, r.squaresDrivable, r.totalTimeS);
}

TEST(CalibratedMission, The2015MeasuredRobotCalibratedCompletesTwoMazesOnTheEmulatedChips)
{
    if (ronny::test::kSanitizedBuild)
        GTEST_SKIP() << "sanitizer build: these missions run in the release build's tests";
    expectCalibratedMission("02-turns.txt");
    expectCalibratedMission("06-loop.txt");
}

} // namespace
} // namespace ronny::emu::test
