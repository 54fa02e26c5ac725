// The emulator's speed per AVR instruction against simavr's bare core (a
// benchmark, not a test): the project's three images run as a robot for a
// stretch of a mission three ways (every instruction counted; every
// instruction run, many per call of simavr's core; as missions run them,
// idle loops not run), and the same number of instructions of each image
// in a bare loop of avr_run_one on a fresh simavr core (no peripherals, no
// events: the fastest simavr can go), alone and with the three cores in
// turns as the robot's slices make them. Figures are per CPU second of
// this process (on a shared machine the wall clock also counts other
// processes' turns), the best of some rounds.
//
//   emu_core_bench [--seconds S] [--rounds N] [--maze FILE] [--fast-only]
//
// --fast-only runs the robot as missions run it and nothing else (for a
// profiler: valgrind --tool=callgrind emu_core_bench --fast-only).
//
// Every robot run must end in the state of the counting one, chip for chip
// (cycles, PC, registers and RAM), and the same world and bus. Exits 1 when
// one differs, so its smoke test can fail.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "emu/emulated_robot.hpp"
#include "sim/maze_file.hpp"

#include <sim_avr.h>
#include <sim_core.h>

using namespace ronny;
using namespace ronny::emu;

namespace {

double cpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return double(now.tv_sec) + double(now.tv_nsec) * 1e-9;
}

EmulatorImages projectImages()
{
    const std::string dir = RONNY_BENCH_IMAGE_DIR;
    return {dir + "/ronny_control.elf", dir + "/ronny_sensor.elf", dir + "/ronny_comm.elf"};
}

// Everything the chips and the world end in, to compare two runs.
struct EndState {
    std::array<uint64_t, kUnitCount> cycles{}, ramHash{};
    std::array<uint32_t, kUnitCount> pc{};
    uint64_t busTransfers = 0, bytesToPc = 0;
    double x = 0.0, y = 0.0, heading = 0.0;

    bool operator==(const EndState &o) const
    {
        return cycles == o.cycles && ramHash == o.ramHash && pc == o.pc && busTransfers == o.busTransfers &&
               bytesToPc == o.bytesToPc && x == o.x && y == o.y && heading == o.heading;
    }
};

// FNV-1a over the registers, the I/O space and the RAM.
uint64_t hashOfData(const Chip &chip)
{
    uint64_t hash = 1469598103934665603u;
    for (unsigned address = 0; address <= mega::kRamEnd; ++address)
        hash = (hash ^ chip.reg(static_cast<mega::Address>(address))) * 1099511628211u;
    return hash;
}

struct RobotRun {
    double cpu = 0.0;
    std::array<uint64_t, kUnitCount> instructions{}, idleLoops{};
    uint64_t steps = 0;
    EndState end;
};

// The robot's three ways to run its chips.
enum class Mode {
    Counting,    // every instruction run, one per call of simavr's core, and counted
    EveryOne,    // every instruction run, many per call
    AsMissions   // idle loops not run (as missions run the chips)
};

RobotRun runRobot(const sim::Maze &maze, SimTime length, Mode mode)
{
    EmulatorOptions options;
    options.countInstructions = mode == Mode::Counting;
    options.skipIdleLoops = mode == Mode::AsMissions;
    EmulatedRobot robot(maze, projectImages(), options);
    const double begin = cpuSeconds();
    robot.runUntil(500 * sim::kMillisecond);
    robot.pressStart();
    robot.runUntil(length);
    RobotRun run;
    run.cpu = cpuSeconds() - begin;
    run.steps = robot.steps();
    for (Unit unit : kUnits) {
        const size_t i = static_cast<size_t>(unit);
        const Chip &chip = robot.chip(unit);
        run.instructions[i] = chip.instructions();
        run.idleLoops[i] = chip.idleLoopsFound();
        run.end.cycles[i] = chip.cycle();
        run.end.pc[i] = chip.pc();
        run.end.ramHash[i] = hashOfData(chip);
    }
    run.end.busTransfers = robot.busMonitor().transfersTotal();
    run.end.bytesToPc = robot.serialLine().bytesReceived();
    run.end.x = robot.world().pose().position.x;
    run.end.y = robot.world().pose().position.y;
    run.end.heading = robot.world().pose().heading;
    if (robot.crash())
        std::printf("  crash: %s\n", robot.crash()->describe().c_str());
    return run;
}

// A fresh simavr core with the image loaded, nothing else.
avr_t *bareCore(const std::string &path)
{
    const ElfImage image = loadElfImage(path, mega::kDeviceName);
    avr_t *avr = avr_make_mcu_by_name(mega::kDeviceName);
    if (avr == nullptr) {
        std::fprintf(stderr, "emu_core_bench: this simavr has no %s\n", mega::kDeviceName);
        std::exit(2);
    }
    avr_init(avr);
    std::vector<uint8_t> flash = image.flash;
    avr_loadcode(avr, flash.data(), static_cast<uint32_t>(flash.size()), 0);
    avr->codeend = image.codeEnd;
    return avr;
}

void freeCore(avr_t *avr)
{
    avr_terminate(avr);
    std::free(avr);
}

// simavr alone: `instructions` calls of avr_run_one (one instruction each)
// and nothing else.
double bareLoopSeconds(const std::string &path, uint64_t instructions)
{
    avr_t *avr = bareCore(path);
    const double begin = cpuSeconds();
    for (uint64_t i = 0; i < instructions; ++i)
        avr->pc = avr_run_one(avr);
    const double seconds = cpuSeconds() - begin;
    freeCore(avr);
    return seconds;
}

// The same bare loops with the three cores taking turns, `perTurn`
// instructions each, as the robot's slices make them: what the turns alone
// cost (each core's code and data leave the caches and the branch
// predictor to the next).
double bareInTurnsSeconds(const EmulatorImages &images, const std::array<uint64_t, kUnitCount> &instructions,
                          uint64_t perTurn)
{
    std::array<avr_t *, kUnitCount> cores{};
    for (Unit unit : kUnits)
        cores[static_cast<size_t>(unit)] = bareCore(images.of(unit));
    std::array<uint64_t, kUnitCount> left = instructions;
    const double begin = cpuSeconds();
    for (bool any = true; any;) {
        any = false;
        for (size_t i = 0; i < kUnitCount; ++i) {
            const uint64_t turn = std::min(perTurn, left[i]);
            avr_t *avr = cores[i];
            for (uint64_t n = 0; n < turn; ++n)
                avr->pc = avr_run_one(avr);
            left[i] -= turn;
            any = any || left[i] > 0;
        }
    }
    const double seconds = cpuSeconds() - begin;
    for (avr_t *avr : cores)
        freeCore(avr);
    return seconds;
}

double millions(uint64_t instructions, double seconds) { return double(instructions) / seconds / 1e6; }


struct Arguments {
    double seconds = 6.0;
    std::string maze = std::string(RONNY_BENCH_MAZE_DIR) + "/02-turns.txt";
    int rounds = 3;
    bool fastOnly = false;
};

bool parse(int argc, char **argv, Arguments &args)
{
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--fast-only") {
            args.fastOnly = true;
        } else if (arg == "--seconds" && i + 1 < argc) {
            args.seconds = std::atof(argv[++i]);
        } else if (arg == "--rounds" && i + 1 < argc) {
            args.rounds = std::atoi(argv[++i]);
        } else if (arg == "--maze" && i + 1 < argc) {
            args.maze = argv[++i];
        } else {
            return false;
        }
    }
    return args.seconds > 0.5 && args.seconds <= 3600.0 && args.rounds >= 1 && args.rounds <= 100;
}

} // namespace

int main(int argc, char **argv)
{
    Arguments args;
    if (!parse(argc, argv, args)) {
        std::fprintf(stderr, "usage: emu_core_bench [--seconds S (over 0.5, at most 3600)] [--rounds N (1-100)] "
                             "[--maze FILE] [--fast-only]\n");
        return 2;
    }
    const sim::MazeReadResult maze = sim::readMazeFile(args.maze);
    if (!maze.maze) {
        for (const std::string &line : sim::describeProblems(maze.problems, args.maze))
            std::fprintf(stderr, "emu_core_bench: %s\n", line.c_str());
        return 2;
    }
    const auto length = static_cast<SimTime>(args.seconds * sim::kSecond);
    std::printf("emu_core_bench: %s, %.1f emulated seconds (start pressed at 0.5 s), best of %d rounds\n",
                args.maze.c_str(), args.seconds, args.rounds);
    if (args.fastOnly) {
        const RobotRun fast = runRobot(*maze.maze, length, Mode::AsMissions);
        std::printf("three chips: %.2f emulated seconds per CPU second; idle loops found: control %llu, sensor %llu, "
                    "comm %llu\n",
                    args.seconds / fast.cpu, static_cast<unsigned long long>(fast.idleLoops[0]),
                    static_cast<unsigned long long>(fast.idleLoops[1]), static_cast<unsigned long long>(fast.idleLoops[2]));
        return 0;
    }

    // Rounds of all three, each timed at its best: on a shared machine the
    // others' load comes and goes, and the best round is the one least
    // disturbed.
    const RobotRun counted = runRobot(*maze.maze, length, Mode::Counting);
    const EmulatorImages images = projectImages();
    std::array<double, kUnitCount> bare{};
    bare.fill(1e300);
    uint64_t total = 0;
    for (uint64_t n : counted.instructions)
        total += n;
    const uint64_t perTurn = std::max<uint64_t>(1, total / (kUnitCount * counted.steps));
    double countedCpu = counted.cpu, everyCpu = 1e300, fastCpu = 1e300, inTurns = 1e300;
    std::array<uint64_t, kUnitCount> idleLoops{};
    bool same = true;
    for (int round = 0; round < args.rounds; ++round) {
        if (round > 0)
            countedCpu = std::min(countedCpu, runRobot(*maze.maze, length, Mode::Counting).cpu);
        const RobotRun every = runRobot(*maze.maze, length, Mode::EveryOne);
        const RobotRun fast = runRobot(*maze.maze, length, Mode::AsMissions);
        everyCpu = std::min(everyCpu, every.cpu);
        fastCpu = std::min(fastCpu, fast.cpu);
        idleLoops = fast.idleLoops;
        same = same && every.end == counted.end && fast.end == counted.end;
        for (Unit unit : kUnits) {
            const size_t i = static_cast<size_t>(unit);
            bare[i] = std::min(bare[i], bareLoopSeconds(images.of(unit), counted.instructions[i]));
        }
        inTurns = std::min(inTurns, bareInTurnsSeconds(images, counted.instructions, perTurn));
    }
    double bareTotal = 0.0;
    for (Unit unit : kUnits) {
        const size_t i = static_cast<size_t>(unit);
        std::printf("  %-8s %11llu instructions; bare loop %6.1f M per CPU second\n", unitName(unit),
                    static_cast<unsigned long long>(counted.instructions[i]),
                    millions(counted.instructions[i], bare[i]));
        bareTotal += bare[i];
    }
    const double bareRate = millions(total, bareTotal);
    std::printf("\nper AVR instruction (M instructions per CPU second, share of the bare loop)\n");
    std::printf("  simavr's bare avr_run_one loop:        %6.1f M/s\n", bareRate);
    std::printf("  the same, the three cores in turns of %llu instructions (the robot's slices): %.1f M/s  %5.1f %%\n",
                static_cast<unsigned long long>(perTurn), millions(total, inTurns),
                100.0 * millions(total, inTurns) / bareRate);
    std::printf("  the robot (all three chips, every peripheral, the bus and the world), every instruction run:\n");
    std::printf("    counting them:                       %6.1f M/s  %5.1f %%\n", millions(total, countedCpu),
                100.0 * millions(total, countedCpu) / bareRate);
    std::printf("    many per call of the core:           %6.1f M/s  %5.1f %%  (%.1f %% of the bare loop in turns)\n",
                millions(total, everyCpu), 100.0 * millions(total, everyCpu) / bareRate,
                100.0 * millions(total, everyCpu) / millions(total, inTurns));
    std::printf("  as missions run it, idle loops not run (the same instructions, emulated):\n");
    std::printf("                                         %6.1f M/s  %5.1f %%  (idle loops found: control %llu, "
                "sensor %llu, comm %llu)\n",
                millions(total, fastCpu), 100.0 * millions(total, fastCpu) / bareRate,
                static_cast<unsigned long long>(idleLoops[0]), static_cast<unsigned long long>(idleLoops[1]),
                static_cast<unsigned long long>(idleLoops[2]));
    std::printf("\nthree chips, emulated seconds per CPU second: %.2f as missions run (every instruction run: %.2f, "
                "counting: %.2f); %llu steps\n",
                args.seconds / fastCpu, args.seconds / everyCpu, args.seconds / countedCpu,
                static_cast<unsigned long long>(counted.steps));
    if (!same) {
        std::printf("\na run ended in another state than the counting run\n");
        return 1;
    }
    std::printf("every run ended in the same state (each chip's cycles, PC, registers and RAM; world; bus)\n");
    return 0;
}
