// `ronny replay FILE --pty [--speed X]`: plays the robot's side of a
// recording (its received records) into a new pseudo-terminal, paced by the
// recorded times divided by the speed, so a ground station can be tested
// against a real session. The terminal's path is the first line on stdout;
// playing starts once a client has opened it and ends with the recording.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "os/pseudo_terminal.hpp"
#include "cli/help_argument.hpp"
#include "cli/recording_input.hpp"
#include "cli/subcommand.hpp"
#include "recording/play_clock.hpp"

namespace ronny::cli {
namespace {

constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 1e6;

struct ReplayArgs {
    std::string file;
    double speed = 1.0;
};

constexpr const char *kReplayUsage = "usage: ronny replay FILE --pty [--speed X]\n";

std::optional<ReplayArgs> replayUsage(const std::string &why)
{
    std::fprintf(stderr, "ronny replay: %s\n%s", why.c_str(), kReplayUsage);
    return std::nullopt;
}

std::optional<double> parseSpeed(const std::string &text)
{
    char *end = nullptr;
    const double speed = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(speed) || speed < kMinSpeed ||
        speed > kMaxSpeed)
        return std::nullopt;
    return speed;
}

std::optional<ReplayArgs> parseReplayArgs(const std::vector<std::string> &args)
{
    ReplayArgs parsed;
    bool pty = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--pty") {
            pty = true;
        } else if (arg == "--speed") {
            if (i + 1 >= args.size())
                return replayUsage("--speed needs a value");
            auto speed = parseSpeed(args[++i]);
            if (!speed)
                return replayUsage("--speed must be a number from 0.01 to 1000000, not \"" +
                                   args[i] + "\"");
            parsed.speed = *speed;
        } else if (arg.size() > 1 && arg[0] == '-') {
            return replayUsage("unknown option " + arg);
        } else if (!parsed.file.empty()) {
            return replayUsage("only one FILE may be given");
        } else {
            parsed.file = arg;
        }
    }
    if (parsed.file.empty())
        return replayUsage("FILE is missing");
    if (!pty)
        return replayUsage("choose where to play (--pty)");
    return parsed;
}

// When a record of the session is due, at `speed` times the recorded pace.
std::chrono::steady_clock::time_point dueTime(std::chrono::steady_clock::time_point start,
                                              uint64_t timeUs, double speed)
{
    const auto scaled = std::chrono::duration<double, std::micro>(static_cast<double>(timeUs) / speed);
    return start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(scaled);
}

// Plays the received records as they are read; false when the client left
// before the end.
bool play(os::PseudoTerminal &terminal, RecordingStream &stream, double speed, uint64_t &bytesPlayed,
          uint64_t &playedUs)
{
    const auto start = std::chrono::steady_clock::now();
    recording::PlayClock clock;
    recording::Record record;
    while (stream.next(record)) {
        if (record.direction != recording::Direction::Received)
            continue;
        bool shortened = false;
        playedUs = clock.timeOf(record.timeUs, shortened);
        if (shortened)
            std::fprintf(stderr, "ronny replay: the record at byte %llu comes after a pause above %llu s; "
                         "played after %llu s\n",
                         static_cast<unsigned long long>(record.fileOffset),
                         static_cast<unsigned long long>(recording::PlayClock::kMaxGapUs / 1000000),
                         static_cast<unsigned long long>(recording::PlayClock::kMaxGapUs / 1000000));
        if (!terminal.idleUntil(dueTime(start, playedUs, speed)) ||
            !terminal.write(record.bytes.data(), record.bytes.size()))
            return false;
        bytesPlayed += record.bytes.size();
    }
    return true;
}

} // namespace

int runReplay(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "replay", kReplayUsage))
        return *status;
    auto parsed = parseReplayArgs(args);
    if (!parsed)
        return 2;
    auto opened = openRecording("replay", parsed->file);
    if (!opened)
        return 1;
    try {
        os::PseudoTerminal terminal;
        std::printf("%s\n", terminal.path().c_str());
        std::fflush(stdout);
        std::fprintf(stderr, "ronny replay: waiting for a client to open %s\n",
                     terminal.path().c_str());
        terminal.waitForClient();
        std::fprintf(stderr, "ronny replay: playing the session at %gx\n", parsed->speed);
        uint64_t bytesPlayed = 0;
        uint64_t playedUs = 0;
        const bool complete = play(terminal, *opened->stream, parsed->speed, bytesPlayed, playedUs);
        if (complete)
            terminal.drain(std::chrono::seconds(2));
        std::fprintf(stderr, "ronny replay: %s: %.3f s of session, %llu bytes played, %llu client bytes ignored\n",
                     complete ? "done" : "the client closed the port", static_cast<double>(playedUs) / 1e6,
                     static_cast<unsigned long long>(bytesPlayed),
                     static_cast<unsigned long long>(terminal.bytesDiscarded()));
        if (!reportDamage("replay", opened->input->name(), *opened->stream))
            return 1;
    } catch (const std::system_error &error) {
        std::fprintf(stderr, "ronny replay: pseudo-terminal: %s\n", error.what());
        return 1;
    }
    return 0;
}

} // namespace ronny::cli
