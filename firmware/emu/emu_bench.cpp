// `ronny-emu bench [--maze FILE]...`: the emulator's figures. For each maze
// (two small bundled ones by default) a whole mission on the emulated chips
// and the same mission in the simulator (`ronny mission`), side by side,
// then the speed (emulated seconds per wall second and per CPU second, and
// each chip's share of the time) and each chip's stack high-water mark. It
// prints; it asserts nothing.
#include <cstdio>
#include <optional>
#include <string>

#include "emu/emu_commands.hpp"
#include "emu/emulated_mission.hpp"
#include "os/program_folder.hpp"
#include "sim/mission_run.hpp"

namespace ronny::emu {

namespace {

std::string yesNo(bool value) { return value ? "yes" : "no"; }

void printRow(const char *what, const std::string &simulated, const std::string &emulated)
{
    std::printf("  %-22s %-22s %s\n", what, simulated.c_str(), emulated.c_str());
}

std::string seconds(double s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", s);
    return text;
}

std::string path(const sim::MissionReport &r)
{
    return yesNo(r.shortestPathCorrect) + " (" + std::to_string(r.rescuePathSquares) + " of " +
           std::to_string(r.optimalPathSquares) + ")";
}

void compare(const std::string &name, const sim::MissionRun &simulated, const EmulatedMissionRun &emulated)
{
    const sim::MissionReport &s = simulated.report, &e = emulated.report;
    std::printf("\n%s\n", name.c_str());
    printRow("", "simulator", "emulated chips");
    printRow("completed", yesNo(s.completed), yesNo(e.completed));
    printRow("mapping time", seconds(s.mappingTimeS), seconds(e.mappingTimeS));
    printRow("rescue time", seconds(s.rescueTimeS), seconds(e.rescueTimeS));
    printRow("total (scored)", seconds(s.totalTimeS), seconds(e.totalTimeS));
    printRow("shortest path", path(s), path(e));
    printRow("collisions", std::to_string(s.collisions), std::to_string(e.collisions));
    printRow("squares explored", std::to_string(s.squaresExplored) + " of " + std::to_string(s.squaresDrivable),
             std::to_string(e.squaresExplored) + " of " + std::to_string(e.squaresDrivable));
    printRow("package in goal", yesNo(s.packageInGoal), yesNo(e.packageInGoal));
    printRow("run length", seconds(sim::seconds(simulated.simulated)), seconds(sim::seconds(emulated.emulated)));
    if (emulated.crash)
        std::printf("  crash: %s\n", emulated.crash->describe().c_str());
    if (emulated.stoodStill)
        std::printf("  the emulated robot stood still for %.0f s and was stopped\n", sim::seconds(kStandstillLimit));
}

// Where the time goes, chip by chip: timing each chip's turns costs a
// tenth of the time, so this is a run of its own (the first maze's first
// ten emulated seconds, the start pressed at once).
void printShares(const sim::Maze &maze, const EmuArguments &args)
{
    EmulatorOptions options = args.emulatorOptions();
    options.timeEachUnit = true;
    EmulatedRobot robot(maze, args.images, options);
    robot.pressStart();
    robot.runUntil(10 * sim::kSecond);
    double total = 0.0;
    for (Unit unit : kUnits)
        total += robot.wallSeconds(unit);
    std::printf("  each chip's share of the chips' time (10 s of the first mission, timed chip by chip):\n   ");
    for (Unit unit : kUnits)
        std::printf(" %s %.0f %%", unitName(unit), 100.0 * robot.wallSeconds(unit) / total);
    std::printf("\n");
}

} // namespace

int runBench(const EmuArguments &args)
{
    std::vector<std::string> mazes = args.mazes;
    if (mazes.empty())
        mazes = {os::dataFolder() + "/mazes/01-straight.txt", os::dataFolder() + "/mazes/08-goal-next-to-start.txt"};
    std::printf("ronny-emu bench: images %s, %s, %s\n", args.images.control.c_str(), args.images.sensor.c_str(),
                args.images.comm.c_str());
    double emulatedTotal = 0.0, wallTotal = 0.0, cpuTotal = 0.0;
    std::array<StackUsage, kUnitCount> deepest{};
    std::optional<sim::Maze> first;
    for (auto &usage : deepest)
        usage.deepest = mega::kRamEnd + 1;
    for (const std::string &file : mazes) {
        const auto maze = loadMazeForEmulator(file);
        if (!maze)
            return 2;
        sim::SimulationOptions simulation;
        simulation.seed = args.seed;
        simulation.world.robot = args.robot;
        const sim::MissionRun simulated = sim::runMission(*maze, simulation);
        if (!first)
            first = maze;
        const EmulatedMissionRun emulated = runEmulatedMission(*maze, args.images, args.emulatorOptions());
        compare(file.substr(file.find_last_of('/') + 1), simulated, emulated);
        emulatedTotal += sim::seconds(emulated.emulated);
        wallTotal += emulated.wallSeconds;
        cpuTotal += emulated.cpuSeconds;
        for (size_t i = 0; i < kUnitCount; ++i) {
            if (emulated.stack[i].deepest < deepest[i].deepest)
                deepest[i] = emulated.stack[i];
        }
    }
    std::printf("\nspeed (emulated seconds per wall second)\n");
    std::printf("  all three chips together: %.2f (%.1f s emulated in %.1f s)\n", emulatedTotal / wallTotal,
                emulatedTotal, wallTotal);
    std::printf("  per CPU second:           %.2f (%.1f s of CPU: on a shared machine the wall time also\n"
                "                            counts the other processes' turns)\n",
                emulatedTotal / cpuTotal, cpuTotal);
    printShares(*first, args);
    std::printf("\nstack high-water mark (deepest over the missions)\n");
    for (Unit unit : kUnits) {
        const StackUsage &usage = deepest[static_cast<size_t>(unit)];
        std::printf("  %-8s %5d B of stack used, %5d B free between the stack and .data/.bss (ends 0x%04x)\n",
                    unitName(unit), usage.usedBytes(), usage.freeBytes(), usage.dataEnd);
    }
    return 0;
}

} // namespace ronny::emu
