// libFuzzer target for ronny-emu's command line (firmware/emu/
// emu_arguments.cpp): the input, split at NUL bytes, is the argument list
// after the program's name. Whatever it holds, the parser gives arguments a
// command can run or the reason it refuses them; arguments it gives name
// one of the commands, one maze (any number for bench), three images, and
// seconds the commands convert to the nanosecond clock exactly (finite,
// from 0 to kMaxEmulatedSeconds). The parser has no length limit of its
// own: the size limit lets a few hundred arguments through.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <variant>
#include <vector>

#include "emu/emu_arguments.hpp"

using namespace ronny::emu;

namespace {

bool inRange(double seconds) { return std::isfinite(seconds) && seconds >= 0.0 && seconds <= kMaxEmulatedSeconds; }

void check(const EmuArguments &a)
{
    const bool known = a.command == "serve" || a.command == "mission" || a.command == "run" || a.command == "bench";
    const bool mazes = a.command == "bench" || a.mazes.size() == 1;
    const bool images = !a.images.control.empty() && !a.images.sensor.empty() && !a.images.comm.empty();
    const bool startAfter = a.startAfter == -1.0 || inRange(a.startAfter);
    if (!known || !mazes || !images || !inRange(a.seconds) || !startAfter || (a.command == "serve" && !a.pty))
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    std::vector<std::string> args;
    std::string arg;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            args.push_back(arg);
            arg.clear();
        } else {
            arg.push_back(static_cast<char>(data[i]));
        }
    }
    if (size > 0)
        args.push_back(arg);
    const auto result = readEmuArguments(args);
    if (const auto *problem = std::get_if<std::string>(&result)) {
        if (problem->empty())
            std::abort();
    } else {
        check(std::get<EmuArguments>(result));
    }
    return 0;
}
