// The 2015-measured robot (0.857 degree per rotation unit, 30 ms motors)
// calibrated as a station calibrates it: its true values written over the
// standard dialect's calibration messages (tests/support/robot_calibration)
// at power-on, each read back, then the mission. The judge (the
// simulator's own account of the true robot) must see every bundled maze
// completed by a shortest path without a collision, and the station's dead
// reckoning (0x41's rotation, summed) must end where the true heading is.
// With the default calibration the same robot fails 12 of 13
// (robot_profile_mission_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/maze_file.hpp"
#include "sim/mission_run.hpp"
#include "tests/support/maze_files.hpp"
#include "tests/support/robot_calibration.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

using namespace ronny::sim;

namespace {

struct CalibratedRun {
    MissionRun run;
    double trueTurnDeg = 0.0;     // the world's heading change, counter-clockwise positive
    double reportedTurnDeg = 0.0; // the sum of 0x41's rotation the PC received
};

uint32_t readBacksIn(const Simulation &sim)
{
    return sim.pcStream().countOf(RONNY_MSG_CONTROL_CALIBRATION) + sim.pcStream().countOf(RONNY_MSG_SENSOR_CALIBRATION);
}

// The writes go out from the first slice on, as a station writes on the
// stand before the start button is pressed (a second later): one at a
// time, the next once a read-back came.
CalibratedRun calibratedMission(const Maze &maze, const RobotProfile &robot,
                                const std::vector<ronny::test::CalibrationWrite> &writes)
{
    SimulationOptions options;
    options.world.robot = robot;
    bool written = false;
    size_t next = 0;
    uint32_t readBacksWhenSent = 0;
    double unwrapped = 0.0, lastHeading = 0.0;
    size_t relaysSeen = 0;
    CalibratedRun result;
    result.run = runMission(maze, options, [&](Simulation &sim) {
        const double heading = sim.world().pose().heading;
        if (!written) {
            written = true;
            lastHeading = heading;
        }
        if (next < writes.size() && (next == 0 || readBacksIn(sim) > readBacksWhenSent)) {
            readBacksWhenSent = readBacksIn(sim);
            sim.pcWrite(ronny::test::calibrationFrames({writes[next++]}));
        }
        unwrapped += std::remainder(heading - lastHeading, 2 * kPi);
        lastHeading = heading;
        const std::vector<OdometryRelay> &relays = sim.pcStream().odometry();
        for (; relaysSeen < relays.size(); ++relaysSeen)
            result.reportedTurnDeg += relays[relaysSeen].rotationDeg;
    });
    // The world's heading grows clockwise as drawn; 0x41 counts counter-clockwise.
    result.trueTurnDeg = -unwrapped * 180.0 / kPi;
    return result;
}

} // namespace

// Measured: 13 of 13 complete (shortest path, no collision); the dead
// reckoning's heading ends within a few degrees of the true one, where
// the default calibration's is off by 14 % of all the turning.
TEST(CalibratedRobotMission, The2015MeasuredRobotCalibratedCompletesEveryBundledMaze)
{
    const RobotProfile measured = ronny::test::loadRobotProfile(std::string(RONNY_ROBOT_DIR) + "/2015-measured.txt");
    const std::vector<ronny::test::CalibrationWrite> writes = ronny::test::trueCalibration(measured);
    const std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(RONNY_MAZE_DIR);
    ASSERT_GE(files.size(), 13u);
    int completed = 0;
    for (const auto &file : files) {
        SCOPED_TRACE(file.filename().string());
        const auto read = readMazeFile(file.string());
        ASSERT_TRUE(read.maze);
        const CalibratedRun calibrated = calibratedMission(*read.maze, measured, writes);
        const MissionReport &r = calibrated.run.report;
        ronny::test::CalibrationReadBacks readBacks;
        readBacks.feed(calibrated.run.pcStream);
        EXPECT_EQ(readBacks.unconfirmed(writes), "");
        EXPECT_TRUE(r.completed);
        EXPECT_TRUE(r.shortestPathCorrect) << r.rescuePathSquares << " squares driven, " << r.optimalPathSquares << " optimal";
        EXPECT_EQ(r.collisions, 0);
        EXPECT_TRUE(r.success()) << missionReportJson(r);
        // One message's worth of turn (6.4 degrees) may still be unsent,
        // and the quadrature keeps up to a tick per wheel.
        EXPECT_NEAR(calibrated.reportedTurnDeg, calibrated.trueTurnDeg, 10.0);
        completed += r.success() ? 1 : 0;
        std::printf("%-28s %s shortest %d, collisions %d, explored %d of %d, %.1f s; turned %.0f deg, dead reckoning %.0f\n",
                    file.filename().string().c_str(), r.success() ? "completed" : "FAILED   ", r.shortestPathCorrect,
                    r.collisions, r.squaresExplored, r.squaresDrivable, r.totalTimeS, calibrated.trueTurnDeg,
                    calibrated.reportedTurnDeg);
    }
    std::printf("2015-measured, calibrated: %d of %zu missions completed\n", completed, files.size());
}
