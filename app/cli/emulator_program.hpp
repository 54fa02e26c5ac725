// The emulator, ronny-emu, is a program of its own (it links simavr, which
// is GPL-3, so nothing of ronny links it): `ronny emu` and
// `ronny mission --emulated` hand their work to it.
#ifndef RONNY_CLI_EMULATOR_PROGRAM_HPP
#define RONNY_CLI_EMULATOR_PROGRAM_HPP

#include <optional>
#include <string>
#include <vector>

namespace ronny::cli {

// $RONNY_EMU, else ronny-emu beside this program, else on the PATH.
std::optional<std::string> findEmulator();

// Replaces this process with `ronny-emu <args>`; returns an exit status only
// when that is impossible (after saying why on stderr).
int execEmulator(const std::vector<std::string> &args, const char *caller);

} // namespace ronny::cli

#endif
