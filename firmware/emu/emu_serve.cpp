// `ronny-emu serve --maze FILE [--seed N] [--mode autonomous|manual] --pty`:
// the emulated robot behind a new pseudo-terminal, like `ronny sim --pty`
// (the terminal's path is the first line on stdout). Emulated time follows
// the wall clock; where the host cannot keep up, it runs as fast as it can
// and the robot's clock falls behind (the link's byte timing stays exact in
// emulated time). The start button is pressed when a client first opens
// the port, but no earlier than a second after power-on: the project's
// images take a press at any time, even one held at power-on, but the 2015
// firmware reads the auto/manual switch only after the button, in either
// position. Runs until SIGINT or SIGTERM, or a crash.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include "emu/emu_commands.hpp"
#include "sim/mission_timeline.hpp"
#include "sim/truth_trace.hpp"
#include "os/pseudo_terminal.hpp"

namespace ronny::emu {

namespace {

// Bytes kept for a client that reads slower than the robot writes.
constexpr size_t kMaxPendingBytes = 64 * 1024;
constexpr int kPollMs = 2;
constexpr SimTime kLongestStep = 20 * sim::kMillisecond;

volatile std::sig_atomic_t stopRequested = 0;
void requestStop(int) { stopRequested = 1; }

double wheelTravelMm(const EmulatedRobot &robot)
{
    const sim::DriveTrain &drive = robot.world().driveTrain();
    return (std::abs(drive.travelledMm(sim::Wheel::Left)) + std::abs(drive.travelledMm(sim::Wheel::Right))) / 2.0;
}

void writeReport(const std::string &path, const EmulatedRobot &robot, const sim::Pose &start, uint64_t dropped)
{
    nlohmann::ordered_json report;
    const sim::Pose &pose = robot.world().pose();
    report["emulated_s"] = sim::seconds(robot.now());
    report["wall_s"] = robot.wallSecondsTotal(); // spent emulating, not the time served
    report["moved_mm"] = std::hypot(pose.position.x - start.position.x, pose.position.y - start.position.y);
    // Along the heading at power-on: positive is forward.
    report["forward_mm"] = (pose.position.x - start.position.x) * std::cos(start.heading) +
                           (pose.position.y - start.position.y) * std::sin(start.heading);
    report["wheel_travel_mm"] = wheelTravelMm(robot);
    report["heading_change_deg"] = std::remainder(pose.heading - start.heading, 2 * 3.14159265358979) * 180.0 / 3.14159265358979;
    report["collisions"] = robot.world().collisions();
    report["bytes_to_pc"] = robot.serialLine().bytesReceived();
    report["bytes_not_delivered"] = dropped;
    report["crash"] = robot.crash() ? nlohmann::json(robot.crash()->describe()) : nlohmann::json(nullptr);
    for (Unit unit : kUnits)
        report["stack_free_bytes"][unitName(unit)] = robot.chip(unit).stackUsage().freeBytes();
    std::ofstream(path) << report.dump() << '\n';
}

} // namespace

int runServe(const EmuArguments &args)
{
    const auto maze = loadMazeForEmulator(args.mazes.front());
    if (!maze)
        return 2;
    EmulatedRobot robot(*maze, args.images, args.emulatorOptions());
    const sim::Pose start = robot.world().pose();
    std::unique_ptr<os::PseudoTerminal> terminal;
    std::unique_ptr<sim::TruthTrace> truth;
    try {
        if (!args.truth.empty())
            truth = std::make_unique<sim::TruthTrace>(args.truth, *maze);
        terminal = std::make_unique<os::PseudoTerminal>();
    } catch (const std::runtime_error &error) { // the truth file, the pseudo-terminal
        std::fprintf(stderr, "ronny-emu: %s\n", error.what());
        return 1;
    }
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    std::printf("%s\n", terminal->path().c_str());
    std::fflush(stdout);

    const auto begin = std::chrono::steady_clock::now();
    const auto wallNow = [&] {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - begin).count();
    };
    bool everConnected = false;
    uint64_t dropped = 0, droppedFromClient = 0, given = 0;
    std::vector<uint8_t> fromClient, toClient;
    while (!stopRequested && !robot.crash()) {
        const bool behind = robot.now() + kPollMs * sim::kMillisecond < wallNow();
        const size_t before = fromClient.size();
        const bool connected = terminal->exchange(behind ? 0 : kPollMs, fromClient);
        if (fromClient.size() > kMaxPendingBytes) { // a client that sends faster than 115200 baud
            droppedFromClient += fromClient.size() - std::max(before, kMaxPendingBytes);
            fromClient.resize(std::max(before, kMaxPendingBytes));
        }
        // The first client presses the start button, once the chips have
        // been on for as long as the mission runs wait (sim/mission_timeline.hpp):
        // the 2015 images read the switch only after the button.
        if (connected && !everConnected && robot.now() >= sim::kMissionStartDelay) {
            everConnected = true;
            robot.pressStart();
        }
        fromClient.erase(fromClient.begin(), fromClient.begin() + static_cast<long>(robot.pcWrite(fromClient)));
        robot.runUntil(std::min<SimTime>(wallNow(), robot.now() + kLongestStep));
        const std::vector<uint8_t> bytes = robot.pcRead();
        if (!connected) {
            dropped += bytes.size(); // nobody listening: the radio drops them
            toClient.clear();
            continue;
        }
        const size_t room = kMaxPendingBytes - std::min(kMaxPendingBytes, toClient.size());
        toClient.insert(toClient.end(), bytes.begin(), bytes.begin() + static_cast<long>(std::min(room, bytes.size())));
        dropped += bytes.size() - std::min(room, bytes.size());
        given += std::min(room, bytes.size());
        if (truth)
            truth->sample(robot.now(), robot.world(), given);
        terminal->writeAvailable(toClient);
    }
    if (!args.report.empty())
        writeReport(args.report, robot, start, dropped);
    if (droppedFromClient > 0)
        std::fprintf(stderr, "ronny-emu: %llu bytes from the client did not fit the link (more than 115200 baud)\n",
                     static_cast<unsigned long long>(droppedFromClient));
    const sim::Pose &pose = robot.world().pose();
    std::fprintf(stderr, "ronny-emu: stopped after %.1f s emulated (the emulation took %.1f s of wall time), robot moved %.0f mm, "
                         "%d collisions, stack free: %s\n",
                 sim::seconds(robot.now()), robot.wallSecondsTotal(),
                 std::hypot(pose.position.x - start.position.x, pose.position.y - start.position.y),
                 robot.world().collisions(), describeStackFree(robot).c_str());
    if (const auto crash = robot.crash()) {
        std::fprintf(stderr, "ronny-emu: %s\n", crash->describe().c_str());
        return kExitCrash;
    }
    if (truth && !truth->error().empty()) {
        std::fprintf(stderr, "ronny-emu: %s\n", truth->error().c_str());
        return 1;
    }
    return 0;
}

} // namespace ronny::emu
