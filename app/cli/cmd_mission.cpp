// `ronny mission --maze FILE [--seed N] [--robot PROFILE] [--json] [--record FILE [--force]]`:
// runs the whole autonomous mission in the simulator, headless, and scores it
// per the competition rules. Exit status 0 only when the mission completed,
// took the shortest path, had no collision and left the package in the goal;
// 1 too when the recording could not be written (an existing file is not
// replaced without --force); 2 for arguments that cannot be used.
// With --emulated the mission runs on the real firmware images on emulated
// chips instead (ronny-emu, docs/emulator.md), scored the same way.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "cli/emulator_program.hpp"
#include "cli/help_argument.hpp"
#include "cli/output.hpp"
#include "cli/robot_argument.hpp"
#include "cli/subcommand.hpp"
#include "recording/writer.hpp"
#include "sim/maze_argument.hpp"
#include "sim/mission_run.hpp"

namespace ronny::cli {
namespace {

constexpr const char *kMissionUsage =
    "usage: ronny mission --maze FILE [--seed N] [--robot PROFILE] [--json] [--record FILE [--force]] [--trace]\n"
    "       ronny mission --emulated --maze FILE [--seed N] [--robot PROFILE] [--json] [--record FILE] [--images DIR]\n"
    "                     [--eeprom-dir DIR]\n"
    "  --robot     the robot's profile: a file or a bundled name (nominal, 2015-measured;\n"
    "              default nominal)\n"
    "  --record    write what the PC received to a session file (the simulator's: not over an\n"
    "              existing one; --emulated replaces it)\n"
    "  --force     replace the --record file if it exists (the simulator only)\n"
    "  --trace     print the robot's state every 10 ms of simulated time to stderr\n"
    "  --emulated  run the firmware images on emulated chips (ronny-emu) instead of the simulator\n";

struct MissionArgs {
    std::string maze;
    uint64_t seed = 1;
    bool json = false;
    bool trace = false;
    bool force = false;
    std::string record;
    std::string robot;
};

std::optional<MissionArgs> missionArgsError(const std::string &why)
{
    std::fprintf(stderr, "ronny mission: %s\n%s", why.c_str(), kMissionUsage);
    return std::nullopt;
}

std::optional<MissionArgs> parseMissionArgs(const std::vector<std::string> &args)
{
    MissionArgs parsed;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--json" || arg == "--trace" || arg == "--force") {
            (arg == "--json" ? parsed.json : arg == "--trace" ? parsed.trace : parsed.force) = true;
            continue;
        }
        if (arg != "--maze" && arg != "--seed" && arg != "--record" && arg != "--robot")
            return missionArgsError("unknown argument " + arg);
        if (i + 1 >= args.size())
            return missionArgsError(arg + " needs a value");
        const std::string &value = args[++i];
        if (arg == "--maze") {
            parsed.maze = value;
        } else if (arg == "--record") {
            parsed.record = value;
        } else if (arg == "--robot") {
            parsed.robot = value;
        } else {
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed.seed);
            if (error != std::errc() || end != value.data() + value.size())
                return missionArgsError("--seed must be a whole number, not \"" + value + "\"");
        }
    }
    if (parsed.maze.empty())
        return missionArgsError("--maze FILE is missing");
    if (parsed.force && parsed.record.empty())
        return missionArgsError("--force goes with --record FILE");
    return parsed;
}

// The session file (docs/recording-format.md) for --record, created before
// the mission runs so that an unwritable path is refused at once: nothing,
// after saying why, when it cannot be made. An existing file is kept unless
// --force (a device such as /dev/null is written to).
std::unique_ptr<recording::Writer> createRecording(const MissionArgs &args)
{
    recording::SessionHeader header;
    header.link = "simulator";
    header.linkSettings = {{"maze", args.maze}, {"seed", std::to_string(args.seed)}, {"mode", "autonomous"}};
    if (!args.robot.empty())
        header.linkSettings.emplace_back("robot", args.robot);
    const auto mode = args.force ? recording::Writer::Mode::Replace : recording::Writer::Mode::NoClobber;
    try {
        return std::make_unique<recording::Writer>(args.record, header, mode);
    } catch (const std::system_error &failure) {
        if (failure.code() == std::errc::file_exists)
            std::fprintf(stderr, "ronny mission: %s exists (give --force to replace it)\n", args.record.c_str());
        else
            std::fprintf(stderr, "ronny mission: cannot write %s\n", failure.what());
    } catch (const std::invalid_argument &failure) {
        std::fprintf(stderr, "ronny mission: cannot record: %s\n", failure.what());
    }
    return nullptr;
}

// What the PC received, each chunk at its simulated time; false after saying
// why when it could not all be written.
bool writeRecording(recording::Writer &writer, const sim::MissionRun &run)
{
    for (const sim::TimedChunk &chunk : run.chunks) {
        const auto timeUs = static_cast<uint64_t>(chunk.at / sim::kMicrosecond);
        if (!writer.appendAt(recording::Direction::Received, timeUs, chunk.bytes.data(), chunk.bytes.size()))
            break;
    }
    writer.close();
    if (writer.error().empty())
        return true;
    std::fprintf(stderr, "ronny mission: cannot write %s\n", writer.error().c_str());
    return false;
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
        if (arg == "--trace" || arg == "--force") {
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
    if (const auto status = answerHelp(args, "mission", kMissionUsage))
        return *status;
    if (std::find(args.begin(), args.end(), "--emulated") != args.end())
        return runEmulatedMission(args);
    const auto parsed = parseMissionArgs(args);
    if (!parsed)
        return 2;
    const auto maze = sim::loadMazeArgument(parsed->maze, "ronny mission: ");
    if (!maze)
        return 2;
    const auto robot = loadRobotArgument(parsed->robot, "ronny mission: ");
    if (!robot)
        return 2;
    std::unique_ptr<recording::Writer> recorder;
    if (!parsed->record.empty() && !(recorder = createRecording(*parsed)))
        return 1;
    sim::SimulationOptions options;
    options.seed = parsed->seed;
    options.world.robot = *robot;
    const sim::MissionRun run =
        sim::runMission(*maze, options, parsed->trace ? traceLine : std::function<void(const sim::Simulation &)>{});
    if (recorder && !writeRecording(*recorder, run))
        return 1;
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
