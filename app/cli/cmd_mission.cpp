// `ronny mission --maze FILE [--seed N] [--json] [--record FILE]`: runs the
// whole autonomous mission in the simulator, headless, and scores it per
// the competition rules. Exit status 0 only when the mission completed,
// took the shortest path, had no collision and left the package in the goal.
// With --emulated the mission runs on the real firmware images on emulated
// chips instead (ronny-emu, docs/emulator.md), scored the same way.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/emulator_program.hpp"
#include "cli/help_argument.hpp"
#include "cli/output.hpp"
#include "cli/subcommand.hpp"
#include "recording/writer.hpp"
#include "sim/maze_argument.hpp"
#include "sim/mission_run.hpp"

namespace ronny::cli {
namespace {

constexpr const char *kMissionUsage =
    "usage: ronny mission --maze FILE [--seed N] [--json] [--record FILE] [--trace]\n"
    "       ronny mission --emulated --maze FILE [--seed N] [--json] [--record FILE] [--images DIR]\n"
    "  --trace     print the robot's state every 10 ms of simulated time to stderr\n"
    "  --emulated  run the firmware images on emulated chips (ronny-emu) instead of the simulator\n";

struct MissionArgs {
    std::string maze;
    uint64_t seed = 1;
    bool json = false;
    bool trace = false;
    std::string record;
};

std::optional<MissionArgs> fail(const std::string &why)
{
    std::fprintf(stderr, "ronny mission: %s\n%s", why.c_str(), kMissionUsage);
    return std::nullopt;
}

std::optional<MissionArgs> parse(const std::vector<std::string> &args)
{
    MissionArgs parsed;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--json" || arg == "--trace") {
            (arg == "--json" ? parsed.json : parsed.trace) = true;
            continue;
        }
        if (arg != "--maze" && arg != "--seed" && arg != "--record")
            return fail("unknown argument " + arg);
        if (i + 1 >= args.size())
            return fail(arg + " needs a value");
        const std::string &value = args[++i];
        if (arg == "--maze") {
            parsed.maze = value;
        } else if (arg == "--record") {
            parsed.record = value;
        } else {
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed.seed);
            if (error != std::errc() || end != value.data() + value.size())
                return fail("--seed must be a whole number, not \"" + value + "\"");
        }
    }
    if (parsed.maze.empty())
        return fail("--maze FILE is missing");
    return parsed;
}

// The session file (docs/recording-format.md) for --record, created before
// the mission runs so that an unwritable path is refused at once.
std::unique_ptr<recording::Writer> createRecording(const MissionArgs &args, std::string &error)
{
    recording::SessionHeader header;
    header.link = "simulator";
    header.linkSettings = {{"maze", args.maze}, {"seed", std::to_string(args.seed)}, {"mode", "autonomous"}};
    try {
        return std::make_unique<recording::Writer>(args.record, header, recording::Writer::Mode::Replace);
    } catch (const std::exception &failure) {
        error = failure.what();
        return nullptr;
    }
}

// What the PC received, each chunk at its simulated time.
bool writeRecording(recording::Writer &writer, const sim::MissionRun &run, std::string &error)
{
    for (const sim::TimedChunk &chunk : run.chunks) {
        const auto timeUs = static_cast<uint64_t>(chunk.at / sim::kMicrosecond);
        if (!writer.appendAt(recording::Direction::Received, timeUs, chunk.bytes.data(), chunk.bytes.size()))
            break;
    }
    writer.close();
    error = writer.error();
    return error.empty();
}

// One line per slice: what the firmware believes next to what is true.
void traceLine(const sim::Simulation &simulation)
{
    const sim::RobotSnapshot s = simulation.snapshot();
    const sim::Pose &pose = simulation.world().pose();
    const sim::Square square = simulation.world().square();
    std::fprintf(stderr,
                 "%8.2f %-13s map(%2d,%2d) h%d | square(%2d,%2d) x%6.0f y%6.0f %4.0fdeg | "
                 "ir %5u %5u %5u %5u %5u | pwm %4d %4d | hits %d\n",
                 sim::seconds(s.at), s.state, s.position.x, s.position.y, s.heading, square.row, square.col,
                 pose.position.x, pose.position.y, pose.heading * 180.0 / 3.14159265358979, s.distancesMm[0],
                 s.distancesMm[1], s.distancesMm[2], s.distancesMm[3], s.distancesMm[4], s.leftPwm, s.rightPwm,
                 simulation.world().collisions());
}

} // namespace

// The emulated mission: everything but --emulated goes to ronny-emu.
int runEmulatedMission(const std::vector<std::string> &args)
{
    std::vector<std::string> forwarded{"mission"};
    for (const std::string &arg : args) {
        if (arg == "--trace") {
            std::fprintf(stderr, "ronny mission: %s works with the simulator only, not with --emulated\n%s",
                         arg.c_str(), kMissionUsage);
            return 2;
        }
        if (arg != "--emulated")
            forwarded.push_back(arg);
    }
    return execEmulator(forwarded, "ronny mission");
}

int runMission(const std::vector<std::string> &args)
{
    if (printedHelp(args, kMissionUsage))
        return 0;
    if (std::find(args.begin(), args.end(), "--emulated") != args.end())
        return runEmulatedMission(args);
    const auto parsed = parse(args);
    if (!parsed)
        return 2;
    const auto maze = sim::loadMazeArgument(parsed->maze, "ronny mission: ");
    if (!maze)
        return 2;
    std::string recordError;
    std::unique_ptr<recording::Writer> recorder;
    if (!parsed->record.empty() && !(recorder = createRecording(*parsed, recordError))) {
        std::fprintf(stderr, "ronny mission: cannot write %s: %s\n", parsed->record.c_str(), recordError.c_str());
        return 2;
    }
    sim::SimulationOptions options;
    options.seed = parsed->seed;
    const sim::MissionRun run =
        sim::runMission(*maze, options, parsed->trace ? traceLine : std::function<void(const sim::Simulation &)>{});
    if (recorder && !writeRecording(*recorder, run, recordError)) {
        std::fprintf(stderr, "ronny mission: cannot write %s: %s\n", parsed->record.c_str(), recordError.c_str());
        return 2;
    }
    if (parsed->json) {
        writeOut(sim::missionReportJson(run.report) + "\n");
    } else {
        writeOut(sim::missionReportText(run.report));
        writeOutf("final state:      %s after %.1f s simulated\n", run.finalState.c_str(),
                    sim::seconds(run.simulated));
        const sim::SimulationCounters &c = run.counters;
        writeOutf("bus:              %u frames, %u arbitrations, %u NACKs, %u dropped, %u refused, "
                    "%.1f %% load\n",
                    c.busTransactions, c.busArbitrations, c.busNacks, c.busDropped, c.busRejected,
                    100.0 * c.busLoad);
        writeOutf("link:             %llu bytes to the PC, %u frames the UART refused, %u decoder errors\n",
                    static_cast<unsigned long long>(c.bytesToPc), c.uartOverflows, run.decoderErrors);
    }
    if (!finishOutput("mission"))
        return 1;
    return run.report.success() ? 0 : 1;
}

} // namespace ronny::cli
