// The PC stream of whole missions, pinned: for a maze and seed the simulator
// is deterministic, so the bytes the PC receives, and the 10 ms slice each
// arrives in, are fixed. A refactor of the firmware or the simulator must
// leave them as they are. A change that is meant to alter the robot's
// behaviour (faster missions, say) changes them: then run this test, check
// that the missions still succeed (mission_test.cpp), and replace the pins
// with the digests it prints.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <string>

#include "sim/maze_file.hpp"
#include "sim/mission_run.hpp"

using namespace ronny::sim;

namespace {

// FNV-1a, 64 bits, over each chunk's time (microseconds, 8 bytes
// little-endian) followed by its bytes.
uint64_t streamDigest(const MissionRun &run)
{
    uint64_t hash = 14695981039346656037ull;
    auto add = [&hash](uint8_t byte) {
        hash ^= byte;
        hash *= 1099511628211ull;
    };
    for (const TimedChunk &chunk : run.chunks) {
        const auto timeUs = static_cast<uint64_t>(chunk.at / kMicrosecond);
        for (int shift = 0; shift < 64; shift += 8)
            add(static_cast<uint8_t>(timeUs >> shift));
        for (uint8_t byte : chunk.bytes)
            add(byte);
    }
    return hash;
}

struct PinnedMission {
    const char *maze;
    uint64_t seed;
    uint64_t digest;
    size_t bytes;
};

class MissionStream : public ::testing::TestWithParam<PinnedMission> {};

TEST_P(MissionStream, IsTheOnePinned)
{
    const PinnedMission &pin = GetParam();
    const auto read = readMazeFile(std::string(RONNY_MAZE_DIR) + "/" + pin.maze);
    ASSERT_TRUE(read.maze) << pin.maze;
    SimulationOptions options;
    options.seed = pin.seed;
    const MissionRun run = runMission(*read.maze, options);
    const uint64_t digest = streamDigest(run);
    std::printf("PinnedMission{\"%s\", %" PRIu64 ", 0x%016" PRIx64 "ull, %zu},\n", pin.maze, pin.seed, digest,
                run.pcStream.size());
    EXPECT_TRUE(run.report.success()) << missionReportJson(run.report);
    EXPECT_EQ(run.pcStream.size(), pin.bytes);
    EXPECT_EQ(digest, pin.digest) << "the PC stream changed";
}

// Taken when the control unit began to report its mission phase (0x37: nine
// reports from power-on to done) and the comm unit to relay odometry every
// 2 ms (each of the sensor unit's messages on its own); the missions
// themselves are as they were when known corners were taken on the move.
// The same in the debug (sanitizer) build and the gcc release build.
// 10-full-15x15 is the bundled 15 x 15 maze the simulator's speed is
// measured on.
INSTANTIATE_TEST_SUITE_P(
    Pinned, MissionStream,
    ::testing::Values(PinnedMission{"02-turns.txt", 1, 0x1110b06101b31c55ull, 26603},
                      PinnedMission{"07-loop-replan.txt", 2, 0xaf139a68a4f8d656ull, 20130},
                      PinnedMission{"09-goal-far.txt", 3, 0xcf6529caf9051292ull, 49015},
                      PinnedMission{"11-start-east.txt", 1, 0xd87ffc5563295fbfull, 19818},
                      PinnedMission{"10-full-15x15.txt", 1, 0xbdee772d8a662f8aull, 92035}),
    [](const ::testing::TestParamInfo<PinnedMission> &info) {
        std::string name = info.param.maze;
        name = name.substr(0, name.find('.'));
        for (char &c : name)
            if (c == '-')
                c = '_';
        return "maze_" + name + "_seed_" + std::to_string(info.param.seed);
    });

} // namespace
