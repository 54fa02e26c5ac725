// `ronny sim --maze FILE [--seed N] [--mode autonomous|manual] [--robot PROFILE] [--truth FILE] --pty`: runs
// the simulated robot in real time and serves the communication unit's side
// of the Bluetooth serial link on a new pseudo-terminal, so any serial
// program (the ground station, a terminal) can open it like the robot. The
// terminal's path is the first line on stdout. In autonomous mode the start
// button is pressed when a client first opens the port. --truth writes the
// robot's true pose as it drives (sim/truth_trace.hpp), to measure the
// station's estimate against. --robot takes the world's robot from a profile
// (docs/robot-profiles.md). Runs until interrupted (SIGINT or SIGTERM).
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "cli/help_argument.hpp"
#include "cli/subcommand.hpp"
#include "cli/robot_argument.hpp"
#include "os/pseudo_terminal.hpp"
#include "sim/maze_argument.hpp"
#include "sim/simulation.hpp"
#include "sim/truth_trace.hpp"

#include "protocol/ronny_protocol.h"

namespace ronny::cli {
namespace {

constexpr const char *kSimUsage =
    "usage: ronny sim --maze FILE [--seed N] [--mode autonomous|manual] [--robot PROFILE] [--truth FILE] --pty\n"
    "  --robot PROFILE  the simulated robot's profile: a file or a bundled name (nominal,\n"
    "                   2015-measured; default nominal)\n"
    "  --truth FILE  write the robot's true pose every 10 ms of simulated time (CSV)\n";
// Bytes kept for a client that reads slower than the robot writes; beyond
// this the link drops bytes, as a Bluetooth module's buffer would.
constexpr size_t kMaxPendingBytes = 64 * 1024;
// The longest the loop sleeps: the clock advances at least this often.
constexpr int kPollMs = 2;

volatile std::sig_atomic_t stopRequested = 0;

void requestStop(int) { stopRequested = 1; }

struct SimArgs {
    std::string maze;
    uint64_t seed = 1;
    sim::RobotMode mode = sim::RobotMode::Autonomous;
    std::string truth;
    std::string robot;
};

std::optional<SimArgs> simArgsError(const std::string &why)
{
    std::fprintf(stderr, "ronny sim: %s\n%s", why.c_str(), kSimUsage);
    return std::nullopt;
}

std::optional<SimArgs> parseSimArgs(const std::vector<std::string> &args)
{
    SimArgs parsed;
    bool pty = false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--pty") {
            pty = true;
            continue;
        }
        if (arg != "--maze" && arg != "--seed" && arg != "--mode" && arg != "--truth" && arg != "--robot")
            return simArgsError("unknown argument " + arg);
        if (i + 1 >= args.size())
            return simArgsError(arg + " needs a value");
        const std::string &value = args[++i];
        if (arg == "--maze") {
            parsed.maze = value;
        } else if (arg == "--truth") {
            parsed.truth = value;
        } else if (arg == "--robot") {
            parsed.robot = value;
        } else if (arg == "--mode") {
            if (value == "autonomous")
                parsed.mode = sim::RobotMode::Autonomous;
            else if (value == "manual")
                parsed.mode = sim::RobotMode::Manual;
            else
                return simArgsError("--mode is autonomous or manual, not \"" + value + "\"");
        } else {
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed.seed);
            if (error != std::errc() || end != value.data() + value.size())
                return simArgsError("--seed must be a whole number, not \"" + value + "\"");
        }
    }
    if (parsed.maze.empty())
        return simArgsError("--maze FILE is missing");
    if (!pty)
        return simArgsError("choose where to serve the link (--pty)");
    return parsed;
}

// Passes the robot's bytes to the client while one is connected, starting
// at a frame boundary: a client that opens the port (or a link that dropped
// bytes) never sees the tail of a frame it missed the start of.
class FrameAlignedRelay {
public:
    FrameAlignedRelay() { ronny_decoder_init(&tracker_, RONNY_DIALECT_STANDARD); }

    void pass(const std::vector<uint8_t> &bytes, bool connected, std::vector<uint8_t> &toClient)
    {
        for (uint8_t byte : bytes) {
            const bool startsFrame = !ronny_decoder_in_frame(&tracker_);
            ronny_decoder_feed_byte(&tracker_, byte, &FrameAlignedRelay::ignore, nullptr);
            const bool room = toClient.size() < kMaxPendingBytes;
            if (!connected || !room) {
                ++dropped_; // nobody listening, or too slow: the radio drops it
                aligned_ = false;
                continue;
            }
            if (!aligned_ && !startsFrame) {
                ++dropped_;
                continue;
            }
            aligned_ = true;
            toClient.push_back(byte);
            ++passed_;
        }
    }
    uint64_t dropped() const { return dropped_; }
    // Bytes given to the client so far.
    uint64_t passed() const { return passed_; }

private:
    static void ignore(void *, const ronny_event *) {}

    ronny_decoder tracker_;
    bool aligned_ = false;
    uint64_t dropped_ = 0;
    uint64_t passed_ = 0;
};

int serve(const SimArgs &args, const sim::Maze &maze, const sim::RobotProfile &robot)
{
    sim::SimulationOptions options;
    options.seed = args.seed;
    options.mode = args.mode;
    options.world.robot = robot;
    sim::Simulation simulation(maze, options);
    std::unique_ptr<sim::TruthTrace> truth;
    if (!args.truth.empty())
        truth = std::make_unique<sim::TruthTrace>(args.truth, maze);
    os::PseudoTerminal terminal;
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    std::printf("%s\n", terminal.path().c_str());
    std::fflush(stdout);
    const auto begin = std::chrono::steady_clock::now();
    bool everConnected = false;
    std::vector<uint8_t> fromClient, toClient;
    FrameAlignedRelay relay;
    while (!stopRequested) {
        fromClient.clear();
        const bool connected = terminal.exchange(kPollMs, fromClient);
        if (connected && !everConnected) {
            everConnected = true;
            if (args.mode == sim::RobotMode::Autonomous)
                simulation.pressStart();
        }
        simulation.pcWrite(fromClient);
        const auto elapsed = std::chrono::steady_clock::now() - begin;
        simulation.runUntil(std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count());
        relay.pass(simulation.pcRead(), connected, toClient);
        if (truth)
            truth->sample(simulation.now(), simulation.world(), relay.passed());
        if (connected)
            terminal.writeAvailable(toClient);
        else
            toClient.clear();
    }
    std::fprintf(stderr, "ronny sim: stopped after %.1f s (%s, %d collisions, %llu bytes not delivered)\n",
                 sim::seconds(simulation.now()), simulation.missionStateName(), simulation.world().collisions(),
                 static_cast<unsigned long long>(relay.dropped()));
    if (truth && !truth->error().empty()) {
        std::fprintf(stderr, "ronny sim: %s\n", truth->error().c_str());
        return 1;
    }
    return 0;
}

} // namespace

int runSim(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "sim", kSimUsage))
        return *status;
    const auto parsed = parseSimArgs(args);
    if (!parsed)
        return 2;
    const auto maze = sim::loadMazeArgument(parsed->maze, "ronny sim: ");
    if (!maze)
        return 2;
    const auto robot = loadRobotArgument(parsed->robot, "ronny sim: ");
    if (!robot)
        return 2;
    try {
        return serve(*parsed, *maze, *robot);
    } catch (const std::runtime_error &error) { // the pseudo-terminal, the truth file
        std::fprintf(stderr, "ronny sim: %s\n", error.what());
        return 1;
    }
}

} // namespace ronny::cli
