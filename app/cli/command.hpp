// One subcommand of the `ronny` tool. Each lives in its own cmd_<name>.cpp and
// is listed once in commands.cpp; main.cpp dispatches and prints the help.
#ifndef RONNY_CLI_COMMAND_HPP
#define RONNY_CLI_COMMAND_HPP

#include <string>
#include <vector>

namespace ronny::cli {

struct Command {
    const char *name;    // "decode"
    const char *usage;   // "decode [--dialect 2015] FILE"
    const char *summary; // one line for `ronny --help`
    // args excludes the program and the command name. Returns the exit status.
    int (*run)(const std::vector<std::string> &args);
};

// Every subcommand, in the order `ronny --help` lists them.
const std::vector<Command> &commands();

} // namespace ronny::cli

#endif
