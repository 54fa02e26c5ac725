// `ronny-emu mission --maze FILE [--seed N] [--json] [--record FILE]`: a
// whole autonomous mission on the emulated chips, scored and printed as
// `ronny mission` prints it (the same JSON with --json), then what only the
// emulator knows: crashes, the stack, the bus. --record writes what the PC
// received as a session file, each 10 ms slice's bytes at its emulated
// time, as `ronny mission --record` does for the simulator. Exit status as
// ronny mission's, or 3 when a chip crashed.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "emu/emu_commands.hpp"
#include "emu/emulated_mission.hpp"
#include "recording/writer.hpp"

namespace ronny::emu {

namespace {

// The session file for --record, created before the mission runs so that an
// unwritable path is refused at once.
std::unique_ptr<recording::Writer> createRecording(const EmuArguments &args, std::string &error)
{
    recording::SessionHeader header;
    header.link = "emulator";
    header.linkSettings = {{"maze", args.mazes.front()}, {"seed", std::to_string(args.seed)}, {"mode", "autonomous"}};
    try {
        return std::make_unique<recording::Writer>(args.record, header, recording::Writer::Mode::Replace);
    } catch (const std::exception &failure) {
        error = failure.what();
        return nullptr;
    }
}

void printText(const EmulatedMissionRun &run)
{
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

} // namespace

int runMissionCommand(const EmuArguments &args)
{
    const auto maze = loadMazeForEmulator(args.mazes.front());
    if (!maze)
        return 2;
    std::string recordError;
    std::unique_ptr<recording::Writer> recorder;
    if (!args.record.empty() && !(recorder = createRecording(args, recordError))) {
        std::fprintf(stderr, "ronny-emu: cannot write %s: %s\n", args.record.c_str(), recordError.c_str());
        return 2;
    }
    // Each slice's bytes as they come: a long run loses nothing when stopped.
    const auto record = [&recorder](EmulatedRobot &robot) {
        const std::vector<uint8_t> bytes = robot.pcRead();
        if (recorder && !bytes.empty())
            recorder->appendAt(recording::Direction::Received, static_cast<uint64_t>(robot.now() / sim::kMicrosecond),
                               bytes.data(), bytes.size());
    };
    const EmulatedMissionRun run = runEmulatedMission(*maze, args.images, args.emulatorOptions(), record);
    if (recorder) {
        recorder->close();
        if (!recorder->error().empty()) {
            std::fprintf(stderr, "ronny-emu: cannot write %s: %s\n", args.record.c_str(), recorder->error().c_str());
            return 2;
        }
    }
    if (args.json)
        std::printf("%s\n", sim::missionReportJson(run.report).c_str());
    else
        printText(run);
    if (run.crash) {
        std::fprintf(stderr, "ronny-emu: %s\n", run.crash->describe().c_str());
        return kExitCrash;
    }
    return run.report.success() ? 0 : 1;
}

} // namespace ronny::emu
