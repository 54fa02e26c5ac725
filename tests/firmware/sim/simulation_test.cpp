#include <gtest/gtest.h>

#include <cmath>

#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"
#include "tests/firmware/sim/sim_test_mazes.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

using namespace ronny::sim;
using ronny::sim::test::straightCorridor;

namespace {

std::vector<uint8_t> autonomousStream(uint64_t seed, SimTime duration)
{
    SimulationOptions options;
    options.seed = seed;
    Simulation sim(straightCorridor(), options);
    sim.runUntil(kSecond);
    sim.pressStart();
    std::vector<uint8_t> stream;
    while (sim.now() < duration) {
        sim.step(37 * kMillisecond); // an odd slice: chunking must not matter
        const auto bytes = sim.pcRead();
        stream.insert(stream.end(), bytes.begin(), bytes.end());
    }
    return stream;
}

std::vector<uint8_t> driveForwardFrame()
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_drive_forward(frame, sizeof frame);
    return {frame, frame + length};
}

std::vector<uint8_t> stopFrame()
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_stop(frame, sizeof frame);
    return {frame, frame + length};
}

// Drives forward at 20 Hz for one second; with `stopAfterMs` >= 0 the PC's
// stop follows the last drive command after that many ms. Returns how long
// after the last drive command the robot came to rest (below 2 mm/s).
SimTime restAfterDriving(int stopAfterMs, double *movedMm)
{
    SimulationOptions options;
    options.mode = RobotMode::Manual;
    Simulation sim(straightCorridor(), options);
    sim.runUntil(kSecond);
    const double startY = sim.world().pose().position.y;
    SimTime lastCommand = 0;
    for (int i = 0; i < 20; ++i) {
        lastCommand = sim.now();
        sim.pcWrite(driveForwardFrame());
        sim.step(i == 19 && stopAfterMs >= 0 ? stopAfterMs * kMillisecond : 50 * kMillisecond);
    }
    if (stopAfterMs >= 0) {
        sim.pcWrite(stopFrame());
    }
    SimTime restAt = kNever;
    while (sim.now() < lastCommand + 2 * kSecond && restAt == kNever) {
        sim.step(kMillisecond);
        if (std::abs(sim.world().speedMmPerS()) < 2.0)
            restAt = sim.now();
    }
    *movedMm = startY - sim.world().pose().position.y;
    return restAt == kNever ? kNever : restAt - lastCommand;
}
} // namespace

TEST(Simulation, StopBrakesTheManualRobotBeforeTheDeadManWould)
{
    double movedWithStop = 0, movedWithoutStop = 0;
    // The stop 10 ms after the last drive command, as the station sends it
    // when Space is pressed while a key drives.
    const SimTime withStop = restAfterDriving(10, &movedWithStop);
    const SimTime withoutStop = restAfterDriving(-1, &movedWithoutStop);
    ASSERT_NE(withStop, kNever);
    ASSERT_NE(withoutStop, kNever);
    EXPECT_GT(movedWithStop, 100.0);
    // The stop crosses the serial link and the bus in a few ms, then the
    // brake: at rest well before the 150 ms dead-man would even begin.
    EXPECT_LT(withStop, 100 * kMillisecond) << "at rest " << withStop / kMillisecond << " ms after the last command";
    EXPECT_LT(withStop + 80 * kMillisecond, withoutStop)
        << "stop: " << withStop / kMillisecond << " ms, dead-man: " << withoutStop / kMillisecond << " ms";
    EXPECT_LT(movedWithStop, movedWithoutStop);
}

TEST(Simulation, TheSameMazeAndSeedGiveByteIdenticalStreams)
{
    const auto first = autonomousStream(5, 20 * kSecond);
    const auto second = autonomousStream(5, 20 * kSecond);
    ASSERT_GT(first.size(), 500u);
    EXPECT_EQ(first, second);
    // Another seed gives other sensor noise, so other bytes.
    EXPECT_NE(first, autonomousStream(6, 20 * kSecond));
}

TEST(Simulation, ResetGoesBackToPowerOn)
{
    Simulation sim(straightCorridor());
    sim.runUntil(3 * kSecond);
    const auto before = sim.pcRead();
    sim.reset();
    EXPECT_EQ(sim.now(), 0);
    sim.runUntil(3 * kSecond);
    EXPECT_EQ(sim.pcRead(), before);
}

TEST(Simulation, ResetLeavesTheModeSwitchWhereItIs)
{
    Simulation sim(straightCorridor());
    sim.setMode(RobotMode::Manual);
    sim.runUntil(1 * kSecond);
    sim.reset();
    EXPECT_EQ(sim.mode(), RobotMode::Manual);
    sim.pressStart();
    sim.runUntil(3 * kSecond);
    EXPECT_STREQ(sim.missionStateName(), "idle"); // a manual robot starts no mission
    sim.setMode(RobotMode::Autonomous);
    sim.reset();
    EXPECT_EQ(sim.mode(), RobotMode::Autonomous);
}

TEST(Simulation, SensorReadingsReachThePcAtFiveHertzAtLineSpeed)
{
    Simulation sim(straightCorridor());
    sim.runUntil(10 * kSecond + 5 * kMillisecond);
    const uint32_t relays = sim.pcStream().countOf(RONNY_MSG_SENSOR_RELAY);
    EXPECT_GE(relays, 49u);
    EXPECT_LE(relays, 51u);
    EXPECT_EQ(sim.pcStream().errors(), 0u);
    // 115200 baud carries at most 11520 bytes a second.
    EXPECT_LE(sim.counters().bytesToPc, 11520u * 10u);
}

TEST(Simulation, ManualDriveForwardMovesAndTheDeadManStopsWithin200ms)
{
    SimulationOptions options;
    options.mode = RobotMode::Manual;
    Simulation sim(straightCorridor(), options);
    sim.runUntil(kSecond);
    const double startY = sim.world().pose().position.y;
    const auto command = driveForwardFrame();
    // 20 Hz for one second, as the ground station sends while a key is held.
    SimTime lastCommand = 0;
    for (int i = 0; i < 20; ++i) {
        lastCommand = sim.now();
        sim.pcWrite(command);
        sim.step(50 * kMillisecond);
    }
    const double movedMm = startY - sim.world().pose().position.y; // forward is file north
    EXPECT_GT(movedMm, 100.0);

    // When does the robot come to rest (below 2 mm/s, as good as standing)?
    SimTime restAt = kNever;
    double yAt200ms = 0;
    while (sim.now() < lastCommand + 2 * kSecond) {
        sim.step(kMillisecond);
        if (sim.now() == lastCommand + 200 * kMillisecond)
            yAt200ms = sim.world().pose().position.y;
        if (restAt == kNever && std::abs(sim.world().speedMmPerS()) < 2.0)
            restAt = sim.now();
    }
    ASSERT_NE(restAt, kNever);
    EXPECT_LE(restAt - lastCommand, 200 * kMillisecond)
        << "at rest " << (restAt - lastCommand) / kMillisecond << " ms after the last command; it rolled "
        << yAt200ms - sim.world().pose().position.y << " mm after the first 200 ms";
    EXPECT_EQ(sim.world().collisions(), 0);

    // The odometry relayed to the PC shows the drive.
    int relayedMm = 0;
    for (const OdometryRelay &relay : sim.pcStream().odometry())
        relayedMm += relay.distanceMm;
    EXPECT_NEAR(relayedMm, startY - sim.world().pose().position.y, 10.0);
}

TEST(Simulation, AMissionStreamDecodesWithoutErrors)
{
    const MissionRun run = runMission(straightCorridor(), {});
    EXPECT_GT(run.pcStream.size(), 1000u);
    EXPECT_EQ(run.decoderErrors, 0u);
    EXPECT_EQ(run.counters.uartOverflows, 0u);
    EXPECT_EQ(run.counters.busDropped, 0u);
}

TEST(Simulation, AWholeMissionRepeatsByteForByte)
{
    SimulationOptions options;
    options.seed = 11;
    const Maze maze = ronny::sim::test::mazeFromText("#######\n#.....#\n#.#.#.#\n#.#.#G#\n#.#.###\n###.###\n###S###\n");
    const MissionRun first = runMission(maze, options);
    const MissionRun second = runMission(maze, options);
    EXPECT_TRUE(first.report.completed);
    EXPECT_EQ(first.pcStream, second.pcStream);
    EXPECT_EQ(first.simulated, second.simulated);
    EXPECT_EQ(missionReportJson(first.report), missionReportJson(second.report));
}

TEST(Simulation, RejectsAnInvalidMaze)
{
    const Maze noGoal = ronny::sim::test::mazeFromText("#.#\n#S#\n");
    EXPECT_THROW(Simulation sim(noGoal), std::invalid_argument);
}
