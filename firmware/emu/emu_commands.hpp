// The commands of ronny-emu, one file each (emu_serve.cpp, emu_mission_command.cpp,
// emu_run.cpp, emu_bench.cpp). Exit status: 0 done (a mission: full
// success), 1 a mission that did not fully succeed, 2 bad input, 3 a chip crashed.
#ifndef RONNY_EMU_EMU_COMMANDS_HPP
#define RONNY_EMU_EMU_COMMANDS_HPP

#include <optional>
#include <string>

#include "emu/emu_arguments.hpp"
#include "sim/maze.hpp"
#include "sim/maze_argument.hpp"

namespace ronny::emu {

constexpr int kExitCrash = 3;

int runServe(const EmuArguments &args);
int runMissionCommand(const EmuArguments &args);
int runRunCommand(const EmuArguments &args);
int runBench(const EmuArguments &args);

// The maze, or nullopt after telling why on stderr (as `ronny` does).
inline std::optional<sim::Maze> loadMazeForEmulator(const std::string &path) { return sim::loadMazeArgument(path); }
// "control 12818 B, sensor 15700 B, comm 15510 B".
std::string describeStackFree(const class EmulatedRobot &robot);

} // namespace ronny::emu

#endif
