// The command line of ronny-emu: the command, the maze, the images and the
// options the commands share. Bad input is reported here, with the usage.
#ifndef RONNY_EMU_EMU_ARGUMENTS_HPP
#define RONNY_EMU_EMU_ARGUMENTS_HPP

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "emu/emulated_robot.hpp"

namespace ronny::emu {

struct EmuArguments {
    std::string command;
    std::vector<std::string> mazes; // --maze, once for most commands, any number for bench
    uint64_t seed = 1;
    SwitchPosition mode = SwitchPosition::Autonomous;
    bool pty = false;
    bool json = false;
    bool trace = false;
    double seconds = 10.0;     // run: how long
    double startAfter = -1.0;  // run: press start after this many seconds (never when negative)
    std::string report;        // serve: a JSON summary written here on exit
    std::string truth;         // serve: the true pose written here as the robot moves
    std::string record;        // mission: what the PC received, as a session file
    sim::RobotProfile robot;   // --robot (docs/robot-profiles.md); the nominal robot without
    std::string eepromDir;     // each chip's EEPROM in a file here (EmulatorOptions::eepromDir)
    EmulatorImages images;

    // The robot's options these arguments choose (seed, switch position, profile).
    EmulatorOptions emulatorOptions() const;
};

extern const char *const kEmuUsage;

// The most emulated seconds an option may ask for: about 11.6 days, beyond
// any run, and far below the 292 years the nanosecond clock holds, so
// every value converts to it exactly as asked.
constexpr double kMaxEmulatedSeconds = 1e6;

// The arguments, or what is wrong with them (one line).
std::variant<EmuArguments, std::string> readEmuArguments(const std::vector<std::string> &args);
// Prints the problem and the usage to stderr and returns nullopt on bad input.
std::optional<EmuArguments> parseEmuArguments(const std::vector<std::string> &args);

} // namespace ronny::emu

#endif
