// `ronny-emu mission --maze FILE [--seed N] [--json]`: a whole autonomous
// mission on the emulated chips, scored and printed as `ronny mission`
// prints it (the same JSON with --json), then what only the emulator knows:
// crashes, the stack, the bus. Exit status as ronny mission's, or 3 when a
// chip crashed.
#include <cstdio>

#include "emu/emu_commands.hpp"
#include "emu/emulated_mission.hpp"

namespace ronny::emu {

int runMissionCommand(const EmuArguments &args)
{
    const auto maze = loadMazeForEmulator(args.mazes.front());
    if (!maze)
        return 2;
    const EmulatedMissionRun run = runEmulatedMission(*maze, args.images, args.emulatorOptions());
    if (args.json) {
        std::printf("%s\n", sim::missionReportJson(run.report).c_str());
    } else {
        std::fputs(sim::missionReportText(run.report).c_str(), stdout);
        std::printf("emulated:         %.1f s in %.1f s of wall time\n", sim::seconds(run.emulated), run.wallSeconds);
        std::printf("stack free:       control %d B, sensor %d B, comm %d B\n", run.stack[0].freeBytes(),
                    run.stack[1].freeBytes(), run.stack[2].freeBytes());
        std::printf("bus:              %u transfers, %u not acknowledged; arbitration lost: control %u, sensor %u, "
                    "comm %u\n",
                    run.busTransfers, run.busIncomplete, run.twi[0].arbitrationLost, run.twi[1].arbitrationLost,
                    run.twi[2].arbitrationLost);
        std::printf("link:             %llu bytes to the PC, %u decoder errors\n",
                    static_cast<unsigned long long>(run.bytesToPc), run.decoderErrors);
        if (run.stoodStill)
            std::printf("ended:            the robot stood still for %.0f s\n", sim::seconds(kStandstillLimit));
        for (Unit unit : kUnits) {
            for (const std::string &warning : run.warnings[static_cast<size_t>(unit)])
                std::printf("warning:          %s: %s\n", unitName(unit), warning.c_str());
        }
    }
    if (run.crash) {
        std::fprintf(stderr, "ronny-emu: %s\n", run.crash->describe().c_str());
        return kExitCrash;
    }
    return run.report.success() ? 0 : 1;
}

} // namespace ronny::emu
