// `ronny-emu run`: a stretch of emulated time with a summary of what each
// chip did: the bus, the serial link, the pins the world saw, crashes,
// warnings and the stack. --trace prints the robot every 100 ms.
#include <cstdio>
#include <map>

#include "emu/emu_commands.hpp"

namespace ronny::emu {

namespace {
void traceLine(const EmulatedRobot &robot)
{
    const sim::Pose &pose = robot.world().pose();
    const sim::DriveTrain &drive = robot.world().driveTrain();
    std::fprintf(stderr, "%8.2f x%6.0f y%6.0f %4.0fdeg | pwm %4d %4d | claw %s | bus %llu\n", sim::seconds(robot.now()),
                 pose.position.x, pose.position.y, pose.heading * 180.0 / 3.14159265358979, drive.pwm(sim::Wheel::Left),
                 drive.pwm(sim::Wheel::Right), robot.world().clawOpen() ? "open" : "closed",
                 static_cast<unsigned long long>(const_cast<EmulatedRobot &>(robot).busMonitor().transfersTotal()));
}
} // namespace

int runRunCommand(const EmuArguments &args)
{
    const auto maze = loadMazeForEmulator(args.mazes.front());
    if (!maze)
        return 2;
    EmulatorOptions options = args.emulatorOptions();
    options.countInstructions = true; // what each chip did, to the instruction
    EmulatedRobot robot(*maze, args.images, options);
    const auto end = static_cast<SimTime>(args.seconds * sim::kSecond);
    const auto startAt = static_cast<SimTime>(args.startAfter * sim::kSecond);
    bool pressed = args.startAfter < 0.0;
    uint64_t bytes = 0;
    while (robot.now() < end && !robot.crash()) {
        const SimTime next = std::min(end, robot.now() + 100 * sim::kMillisecond);
        robot.runUntil(pressed ? next : std::min(next, startAt));
        if (!pressed && robot.now() >= startAt) {
            robot.pressStart();
            pressed = true;
        }
        bytes += robot.pcRead().size();
        if (args.trace)
            traceLine(robot);
    }
    std::printf("emulated:   %.3f s in %.2f s of wall time\n", sim::seconds(robot.now()), robot.wallSecondsTotal());
    std::printf("link:       %llu bytes to the PC, %u messages, %u decoder errors, %u framing errors\n",
                static_cast<unsigned long long>(bytes), robot.pcStream().messages(), robot.pcStream().errors(),
                robot.serialLine().framingErrors());
    std::map<std::pair<int, int>, int> kinds;
    for (const I2cTransfer &transfer : robot.busMonitor().transfers())
        ++kinds[{transfer.address(), transfer.data.empty() ? -1 : transfer.data[0]}];
    std::printf("bus:        %llu transfers, %llu not acknowledged\n",
                static_cast<unsigned long long>(robot.busMonitor().transfersTotal()),
                static_cast<unsigned long long>(robot.busMonitor().incompleteTotal()));
    for (const auto &[kind, count] : kinds)
        std::printf("            to 0x%02x, header 0x%02x: %d\n", kind.first, kind.second & 0xFF, count);
    for (Unit unit : kUnits) {
        const TwiCounters &twi = robot.peripherals(unit).twi.controller().counters();
        std::printf("%-8s    %llu instructions, TWI: %u starts, %u arbitration lost, %u NACKs\n", unitName(unit),
                    static_cast<unsigned long long>(robot.chip(unit).instructions()), twi.starts, twi.arbitrationLost,
                    twi.nacksReceived);
        for (const std::string &warning : robot.chip(unit).warnings())
            std::printf("            warning: %s\n", warning.c_str());
    }
    const sim::Pose &pose = robot.world().pose();
    std::printf("world:      at x %.0f y %.0f mm, heading %.0f deg, %d collisions, claw %s\n", pose.position.x,
                pose.position.y, pose.heading * 180.0 / 3.14159265358979, robot.world().collisions(),
                robot.world().clawOpen() ? "open" : "closed");
    std::printf("stack free: %s\n", describeStackFree(robot).c_str());
    if (const auto crash = robot.crash()) {
        std::fprintf(stderr, "ronny-emu: %s\n", crash->describe().c_str());
        return kExitCrash;
    }
    return 0;
}

} // namespace ronny::emu
