// `ronny emu --maze FILE [--seed N] [--mode autonomous|manual] [--robot PROFILE] --pty`: the
// robot's real firmware images on emulated chips behind a new
// pseudo-terminal, as `ronny sim --pty` serves the simulated robot (the
// terminal's path is the first line on stdout). The work is done by
// ronny-emu (docs/emulator.md); this command checks nothing itself and
// passes every argument on.
#include <string>
#include <vector>

#include "cli/emulator_program.hpp"
#include "cli/help_argument.hpp"
#include "cli/subcommand.hpp"

namespace ronny::cli {

namespace {
constexpr const char *kEmuUsage =
    "usage: ronny emu --maze FILE [--seed N] [--mode autonomous|manual] [--robot PROFILE] --pty\n"
    "                 [--images DIR | --control FILE --sensor FILE --comm FILE] [--report FILE] [--truth FILE]\n"
    "                 [--eeprom-dir DIR]\n"
    "  --eeprom-dir DIR  each chip's EEPROM (the calibration) in a file there, kept over restarts\n";
} // namespace

int runEmu(const std::vector<std::string> &args)
{
    if (const auto status = answerHelp(args, "emu", kEmuUsage))
        return *status;
    std::vector<std::string> forwarded{"serve"};
    forwarded.insert(forwarded.end(), args.begin(), args.end());
    return execEmulator(forwarded, "ronny emu");
}

} // namespace ronny::cli
