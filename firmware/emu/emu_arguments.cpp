#include "emu/emu_arguments.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "os/program_folder.hpp"
#include "sim/robot_profile_argument.hpp"

namespace ronny::emu {

const char *const kEmuUsage =
    "usage: ronny-emu COMMAND [OPTIONS]\n"
    "  serve   --maze FILE [--seed N] [--mode autonomous|manual] --pty [--report FILE] [--truth FILE]\n"
    "          the robot on emulated chips behind a new pseudo-terminal (path on the first line);\n"
    "          the start button is pressed when a client first opens it; --truth writes the\n"
    "          robot's true pose every 10 ms of emulated time (CSV)\n"
    "  mission --maze FILE [--seed N] [--json] [--record FILE]\n"
    "          a whole autonomous mission, scored as `ronny mission` scores it; --record writes\n"
    "          what the PC received as a session file (link \"emulator\")\n"
    "  run     --maze FILE [--seconds S] [--start-after S] [--mode autonomous|manual] [--trace]\n"
    "          run for S emulated seconds and print what the chips did\n"
    "  bench   [--maze FILE]...\n"
    "          speed, stack use and mission results next to the simulator's\n"
    "every command: --robot PROFILE  the robot's physical facts and wiring: a file or a bundled\n"
    "          name (nominal, 2015-measured; default nominal)\n"
    "          --eeprom-dir DIR each chip's EEPROM in DIR/control.eeprom, sensor.eeprom,\n"
    "          comm.eeprom (4096 bytes each; a missing file is a blank EEPROM, created at the\n"
    "          first write), so a restart keeps the calibration; without it the EEPROMs start\n"
    "          blank and are forgotten at exit\n"
    "images (default: $RONNY_IMAGES, else firmware/ in the data folder, share/ronny beside bin/):\n"
    "  --images DIR   ronny_control.elf, ronny_sensor.elf, ronny_comm.elf in DIR\n"
    "  --control FILE, --sensor FILE, --comm FILE   one image each\n";

namespace {

using Result = std::variant<EmuArguments, std::string>;

Result fail(const std::string &why) { return why; }

// A plain decimal number of seconds (no sign, no blanks, no hex, not inf
// or nan) from 0 to kMaxEmulatedSeconds.
bool seconds(const std::string &text, double &out)
{
    const char *const end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, out);
    return error == std::errc() && stop == end && std::isfinite(out) && out >= 0.0 && out <= kMaxEmulatedSeconds;
}

// A profile's problems as one message, a line each.
std::string joinedProblems(const std::vector<std::string> &problems)
{
    std::string text;
    for (const std::string &problem : problems)
        text += (text.empty() ? "" : "\nronny-emu: ") + problem;
    return text;
}

std::string defaultImageDirectory()
{
    if (const char *fromEnvironment = std::getenv("RONNY_IMAGES"); fromEnvironment && *fromEnvironment)
        return fromEnvironment;
    return os::dataFolder() + "/firmware";
}

} // namespace

EmulatorOptions EmuArguments::emulatorOptions() const
{
    EmulatorOptions options;
    options.seed = seed;
    options.mode = mode;
    options.world.robot = robot;
    options.eepromDir = eepromDir;
    return options;
}

std::optional<EmuArguments> parseEmuArguments(const std::vector<std::string> &args)
{
    Result result = readEmuArguments(args);
    if (auto *problem = std::get_if<std::string>(&result)) {
        std::fprintf(stderr, "ronny-emu: %s\n%s", problem->c_str(), kEmuUsage);
        return std::nullopt;
    }
    return std::get<EmuArguments>(std::move(result));
}

Result readEmuArguments(const std::vector<std::string> &args)
{
    if (args.empty())
        return fail("no command");
    EmuArguments parsed;
    parsed.command = args[0];
    if (parsed.command != "serve" && parsed.command != "mission" && parsed.command != "run" &&
        parsed.command != "bench")
        return fail("unknown command \"" + parsed.command + "\"");
    std::string directory = defaultImageDirectory();
    std::string control, sensor, comm;
    for (size_t i = 1; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (arg == "--pty" || arg == "--json" || arg == "--trace") {
            (arg == "--pty" ? parsed.pty : arg == "--json" ? parsed.json : parsed.trace) = true;
            continue;
        }
        static const char *const kValued[] = {"--maze",   "--seed",    "--mode",    "--seconds", "--start-after",
                                              "--report", "--record",  "--images",  "--control", "--sensor",
                                              "--comm",   "--truth",   "--robot",   "--eeprom-dir"};
        bool known = false;
        for (const char *name : kValued)
            known = known || arg == name;
        if (!known)
            return fail("unknown argument " + arg);
        if (i + 1 >= args.size())
            return fail(arg + " needs a value");
        const std::string &value = args[++i];
        if (arg == "--maze") {
            parsed.mazes.push_back(value);
        } else if (arg == "--seed") {
            const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed.seed);
            if (error != std::errc() || end != value.data() + value.size())
                return fail("--seed must be a whole number, not \"" + value + "\"");
        } else if (arg == "--mode") {
            if (value != "autonomous" && value != "manual")
                return fail("--mode is autonomous or manual, not \"" + value + "\"");
            parsed.mode = value == "manual" ? SwitchPosition::Manual : SwitchPosition::Autonomous;
        } else if (arg == "--seconds" || arg == "--start-after") {
            double number = 0.0;
            if (!seconds(value, number))
                return fail(arg + " must be a number of seconds from 0 to " +
                            std::to_string(static_cast<long>(kMaxEmulatedSeconds)) + ", not \"" + value + "\"");
            (arg == "--seconds" ? parsed.seconds : parsed.startAfter) = number;
        } else if (arg == "--report") {
            parsed.report = value;
        } else if (arg == "--truth") {
            parsed.truth = value;
        } else if (arg == "--record") {
            parsed.record = value;
        } else if (arg == "--eeprom-dir") {
            parsed.eepromDir = value;
        } else if (arg == "--images") {
            directory = value;
        } else if (arg == "--robot") {
            auto profile = sim::readRobotProfileArgument(value, os::dataFolder() + "/robots");
            if (auto *problems = std::get_if<std::vector<std::string>>(&profile))
                return fail(joinedProblems(*problems));
            parsed.robot = std::get<sim::RobotProfile>(profile);
        } else {
            (arg == "--control" ? control : arg == "--sensor" ? sensor : comm) = value;
        }
    }
    parsed.images.control = control.empty() ? directory + "/ronny_control.elf" : control;
    parsed.images.sensor = sensor.empty() ? directory + "/ronny_sensor.elf" : sensor;
    parsed.images.comm = comm.empty() ? directory + "/ronny_comm.elf" : comm;
    if (parsed.command != "bench" && parsed.mazes.size() != 1)
        return fail(parsed.mazes.empty() ? "--maze FILE is missing" : "one --maze, please");
    if (parsed.command == "serve" && !parsed.pty)
        return fail("choose where to serve the link (--pty)");
    if (!parsed.record.empty() && parsed.command != "mission")
        return fail("--record works with mission only");
    return parsed;
}

} // namespace ronny::emu
