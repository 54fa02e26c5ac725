// `ronny`: the project's command-line tool. Each subcommand lives in its own
// file (see subcommand_list.cpp); this file only dispatches and prints the help.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli/output.hpp"
#include "cli/subcommand.hpp"
#include "version/ronny_version.h"

namespace {

std::string helpText()
{
    std::string text = "Usage: ronny COMMAND [OPTIONS]\n\n"
                       "The Ronny rescue robot's tools: protocol, simulator and recordings.\n\n"
                       "Commands:\n";
    for (const auto &command : ronny::cli::subcommands()) {
        char line[512];
        std::snprintf(line, sizeof line, "  %-10s %s\n             usage: ronny %s\n", command.name,
                      command.summary, command.usage);
        text += line;
    }
    return text + "\nOptions:\n  -h, --help     show this help\n"
                  "  -v, --version  show the version\n"
                  "  COMMAND --help  show a command's usage\n";
}

// The answer to --help or --version: 0, or 1 when it could not be written.
int answer(const std::string &text)
{
    ronny::cli::writeOut(text);
    return ronny::cli::finishOutput(nullptr) ? 0 : 1;
}

// Runs a command; an exception it did not expect (memory exhausted, a
// library's error) ends it with a message and status 1, never an abort.
int runGuarded(const ronny::cli::Subcommand &command, const std::vector<std::string> &args)
{
    try {
        return command.run(args);
    } catch (const std::exception &error) {
        std::fprintf(stderr, "ronny %s: %s\n", command.name, error.what());
        return 1;
    }
}

} // namespace

int main(int argc, char **argv)
{
    if (argc < 2) {
        std::fputs(helpText().c_str(), stderr);
        return 2;
    }
    const std::string first = argv[1];
    if (first == "-h" || first == "--help" || first == "help")
        return answer(helpText());
    if (first == "-v" || first == "--version")
        return answer(std::string("ronny ") + RONNY_VERSION + "\n");
    for (const auto &command : ronny::cli::subcommands()) {
        if (first == command.name)
            return runGuarded(command, std::vector<std::string>(argv + 2, argv + argc));
    }
    std::fprintf(stderr, "ronny: unknown command \"%s\" (see ronny --help)\n", first.c_str());
    return 2;
}
