// Headless speed of the simulator (a benchmark, not a test): how many times
// faster than real time the three firmware cores, bus, UART and world run
// on one core, per mission as `ronny mission` runs it. Goal: at least 1,500x
// on the bundled 15 x 15 maze. Figures are of the process's CPU time (on a
// shared machine the wall clock also counts other processes' turns) and,
// for reference, of the wall clock. Then the mission figures (the score's
// parts) of the bundled mazes and of generated mazes for seeds 1 to 50.
//
//   sim_bench MAZE_DIR [--smoke]
//   sim_bench --robustness
//
// --robustness runs the mission figures of the robustness checks instead:
// generated seeds 51-150, seeds 1-30 with doubled IR noise and with other
// motor mismatches than the default world's, and full 15 x 15 mazes.
//
// Exits 1 when a mission did not succeed, so its smoke test can fail.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/maze_file.hpp"
#include "sim/maze_generate.hpp"
#include "sim/mission_run.hpp"
#include "sim/simulation.hpp"
#include "tests/support/maze_files.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

using namespace ronny::sim;

namespace {

using Clock = std::chrono::steady_clock;

double wallSeconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double cpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}

// The busiest steady load: turning in place under manual control, so the
// encoders, the 0x41 traffic on the bus and the relays never rest.
double manualTurningSpeedup(const Maze &maze, SimTime duration)
{
    SimulationOptions options;
    options.mode = RobotMode::Manual;
    Simulation sim(maze, options);
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = ronny_pack_turn_left(frame, sizeof frame);
    const double begin = cpuSeconds();
    while (sim.now() < duration) {
        sim.pcWrite(frame, length);
        sim.step(50 * kMillisecond);
        sim.pcRead();
    }
    return seconds(sim.now()) / (cpuSeconds() - begin);
}

// Mapping, rescue and total time of a set of missions: the means and the
// slowest mapping + rescue (the competition allows 5 minutes for both).
class MissionFigures {
public:
    void add(const std::string &name, const MissionReport &report)
    {
        ++runs_;
        successes_ += report.success() ? 1 : 0;
        mapping_ += report.mappingTimeS;
        rescue_ += report.rescueTimeS;
        total_ += report.totalTimeS;
        slowestTotal_ = std::max(slowestTotal_, report.totalTimeS);
        const double both = report.mappingTimeS + report.rescueTimeS;
        if (both > slowest_) {
            slowest_ = both;
            slowestName_ = name;
        }
    }
    bool allSucceeded() const { return successes_ == runs_; }
    void print(const char *what) const
    {
        std::printf("%s: %d of %d succeeded; mean mapping %.1f s, rescue %.1f s, total %.1f s; "
                    "slowest total %.1f s; slowest mapping + rescue %.1f s (%s)\n",
                    what, successes_, runs_, mapping_ / runs_, rescue_ / runs_, total_ / runs_, slowestTotal_,
                    slowest_, slowestName_.c_str());
    }

private:
    int runs_ = 0;
    int successes_ = 0;
    double mapping_ = 0, rescue_ = 0, total_ = 0, slowestTotal_ = 0, slowest_ = 0;
    std::string slowestName_;
};

// Generated mazes for seeds first..last in one world.
MissionFigures generatedMissions(uint64_t first, uint64_t last, const WorldOptions &world, double fill = 0.5)
{
    MissionFigures figures;
    for (uint64_t seed = first; seed <= last; ++seed) {
        SimulationOptions options;
        options.seed = seed;
        options.world = world;
        MazeGenerateOptions maze;
        maze.seed = seed;
        maze.fill = fill;
        figures.add("seed " + std::to_string(seed), runMission(generateMaze(maze), options).report);
    }
    return figures;
}

int robustness()
{
    const WorldOptions nominal;
    WorldOptions noisy;
    noisy.irNoiseScale = 2.0;
    bool all = true;
    auto show = [&all](const MissionFigures &figures, const char *what) {
        figures.print(what);
        all = all && figures.allSucceeded();
    };
    show(generatedMissions(51, 150, nominal), "generated seeds 51-150");
    show(generatedMissions(1, 30, noisy), "seeds 1-30, 2 x IR noise");
    for (const double mismatch : {-0.06, 0.0, 0.06}) {
        WorldOptions world;
        world.robot.motorMismatch = mismatch;
        const std::string what = "seeds 1-30, motor mismatch " + std::to_string(int(mismatch * 100)) + " %";
        show(generatedMissions(1, 30, world), what.c_str());
    }
    show(generatedMissions(1, 10, nominal, 1.0), "full 15 x 15, seeds 1-10");
    show(generatedMissions(11, 30, nominal, 1.0), "full 15 x 15, seeds 11-30");
    return all ? 0 : 1;
}

} // namespace

int main(int argc, char **argv)
{
    if (argc == 2 && std::string(argv[1]) == "--robustness")
        return robustness();
    // --smoke: one maze, a short turn and one generated mission, so the
    // ctest run only shows that the bench still works.
    const bool smoke = argc == 3 && std::string(argv[2]) == "--smoke";
    if (argc != 2 && !smoke) {
        std::fprintf(stderr, "usage: %s MAZE_DIR [--smoke] | --robustness\n", argv[0]);
        return 2;
    }
    std::vector<std::filesystem::path> files = ronny::test::mazeFilesIn(argv[1]);
    if (smoke && files.size() > 1)
        files.resize(1);
    double simulated = 0, cpu = 0, wall = 0;
    std::vector<Maze> mazes;
    MissionFigures bundled;
    for (const auto &file : files) {
        const auto read = readMazeFile(file.string());
        if (!read.maze)
            continue;
        mazes.push_back(*read.maze);
        const auto wallBegin = Clock::now();
        const double cpuBegin = cpuSeconds();
        const MissionRun run = runMission(*read.maze, {});
        const double took = cpuSeconds() - cpuBegin;
        const double tookWall = wallSeconds(wallBegin);
        simulated += seconds(run.simulated);
        cpu += took;
        wall += tookWall;
        bundled.add(file.filename().string(), run.report);
        std::printf("%-28s %7.1f s simulated in %6.3f s CPU: %6.0fx real time (wall %6.0fx; %s)\n",
                    file.filename().c_str(), seconds(run.simulated), took, seconds(run.simulated) / took,
                    seconds(run.simulated) / tookWall, run.finalState.c_str());
    }
    if (mazes.empty()) {
        std::fprintf(stderr, "no mazes in %s\n", argv[1]);
        return 2;
    }
    std::printf("missions: %.1f s simulated in %.2f s of CPU time: %.0fx real time (wall %.0fx)\n", simulated,
                cpu, simulated / cpu, simulated / wall);
    const double turning = manualTurningSpeedup(mazes.front(), (smoke ? 5 : 120) * kSecond);
    std::printf("manual turning (encoders and bus busy): %.0fx real time\n", turning);

    bundled.print("bundled mazes");
    MissionFigures generated;
    const uint64_t seeds = smoke ? 1 : 50;
    for (uint64_t seed = 1; seed <= seeds; ++seed) {
        SimulationOptions options;
        options.seed = seed;
        generated.add("seed " + std::to_string(seed), runMission(generateMaze({seed, 15, 0}), options).report);
    }
    generated.print(smoke ? "generated maze, seed 1" : "generated mazes, seeds 1-50");
    return bundled.allSucceeded() && generated.allSucceeded() ? 0 : 1;
}
