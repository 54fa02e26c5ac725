// Headless speed of the simulator (a benchmark, not a test): how many times
// faster than real time the three firmware cores, bus, UART and world run
// on one core. Goal: at least 100x.
//
//   ronny_sim_benchmark MAZE_DIR
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "maze_file.hpp"
#include "mission_run.hpp"
#include "simulation.hpp"

extern "C" {
#include "ronny_protocol.h"
}

using namespace ronny::sim;

namespace {

using Clock = std::chrono::steady_clock;

double wallSeconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The busiest steady load: turning in place under manual control, so the
// encoders, the 0x41 traffic on the bus and the relays never rest.
double manualTurningSpeedup(const Maze &maze, SimTime duration)
{
    SimulationOptions options;
    options.mode = RobotMode::Manual;
    Simulation sim(maze, options);
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_turn_left(frame, sizeof frame);
    const auto begin = Clock::now();
    while (sim.now() < duration) {
        sim.pcWrite(frame, length);
        sim.step(50 * kMillisecond);
        sim.pcRead();
    }
    return seconds(sim.now()) / wallSeconds(begin);
}

} // namespace

int main(int argc, char **argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s MAZE_DIR\n", argv[0]);
        return 2;
    }
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(argv[1]))
        if (entry.path().extension() == ".txt")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::fprintf(stderr, "no mazes in %s\n", argv[1]);
        return 2;
    }
    double simulated = 0, wall = 0;
    std::vector<Maze> mazes;
    for (const auto &file : files) {
        const auto read = readMazeFile(file.string());
        if (!read.maze)
            continue;
        mazes.push_back(*read.maze);
        const auto begin = Clock::now();
        const MissionRun run = runMission(*read.maze, {});
        const double took = wallSeconds(begin);
        simulated += seconds(run.simulated);
        wall += took;
        std::printf("%-28s %7.1f s simulated in %6.3f s: %6.0fx real time (%s)\n", file.filename().c_str(),
                    seconds(run.simulated), took, seconds(run.simulated) / took, run.finalState.c_str());
    }
    std::printf("missions: %.1f s simulated in %.2f s of wall time: %.0fx real time\n", simulated, wall,
                simulated / wall);
    const double turning = manualTurningSpeedup(mazes.front(), 120 * kSecond);
    std::printf("manual turning (encoders and bus busy): %.0fx real time\n", turning);
    return 0;
}
