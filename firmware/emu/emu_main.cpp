// ronny-emu: the robot's three firmware images on emulated ATmega1284Ps
// (docs/emulator.md). A program of its own because it links simavr (GPL-3);
// `ronny emu` and `ronny mission --emulated` run it.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "emu/emu_commands.hpp"
#include "version/ronny_version.h"

namespace ronny::emu {

std::string describeStackFree(const EmulatedRobot &robot)
{
    std::string text;
    for (Unit unit : kUnits) {
        if (!text.empty())
            text += ", ";
        text += std::string(unitName(unit)) + " " + std::to_string(robot.chip(unit).stackUsage().freeBytes()) + " B";
    }
    return text;
}

} // namespace ronny::emu

int main(int argc, char **argv)
{
    using namespace ronny::emu;
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
        std::fputs(kEmuUsage, stdout);
        return 0;
    }
    if (!args.empty() && (args[0] == "-v" || args[0] == "--version")) {
        std::printf("ronny-emu %s\n", RONNY_VERSION);
        return 0;
    }
    const auto parsed = parseEmuArguments(args);
    if (!parsed)
        return 2;
    try {
        if (parsed->command == "serve")
            return runServe(*parsed);
        if (parsed->command == "mission")
            return runMissionCommand(*parsed);
        if (parsed->command == "run")
            return runRunCommand(*parsed);
        return runBench(*parsed);
    } catch (const ImageError &error) {
        std::fprintf(stderr, "ronny-emu: %s\n", error.what());
        return 2;
    } catch (const std::exception &error) {
        std::fprintf(stderr, "ronny-emu: %s\n", error.what());
        return 2;
    }
}
