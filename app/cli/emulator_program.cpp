#include "cli/emulator_program.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <unistd.h>

#include "os/program_folder.hpp"

namespace ronny::cli {

namespace {
constexpr const char *kProgram = "ronny-emu";

bool executable(const std::string &path) { return !path.empty() && ::access(path.c_str(), X_OK) == 0; }
} // namespace

std::optional<std::string> findEmulator()
{
    if (const char *chosen = std::getenv("RONNY_EMU"); chosen && *chosen)
        return executable(chosen) ? std::optional<std::string>(chosen) : std::nullopt;
    if (const std::string folder = os::programFolder(); !folder.empty()) {
        const std::string beside = folder + "/" + kProgram;
        if (executable(beside))
            return beside;
    }
    if (const char *path = std::getenv("PATH")) {
        std::istringstream directories(path);
        for (std::string directory; std::getline(directories, directory, ':');) {
            const std::string candidate = (directory.empty() ? "." : directory) + "/" + kProgram;
            if (executable(candidate))
                return candidate;
        }
    }
    return std::nullopt;
}

int execEmulator(const std::vector<std::string> &args, const char *caller)
{
    const auto program = findEmulator();
    if (!program) {
        std::fprintf(stderr,
                     "%s: the emulator ronny-emu was not found (set RONNY_EMU, or build it: it needs simavr, "
                     "Debian package libsimavr-dev, and is built with -DRONNY_BUILD_EMU=ON; docs/emulator.md)\n",
                     caller);
        return 2;
    }
    std::vector<char *> argv;
    argv.push_back(const_cast<char *>(program->c_str()));
    for (const std::string &arg : args)
        argv.push_back(const_cast<char *>(arg.c_str()));
    argv.push_back(nullptr);
    std::fflush(stdout);
    ::execv(program->c_str(), argv.data());
    std::fprintf(stderr, "%s: cannot run %s: %s\n", caller, program->c_str(), std::strerror(errno));
    return 2;
}

} // namespace ronny::cli
