// One subcommand of the `ronny` tool. Each lives in its own cmd_<name>.cpp and
// is listed once in subcommand_list.cpp; main.cpp dispatches and prints the
// help.
#ifndef RONNY_CLI_SUBCOMMAND_HPP
#define RONNY_CLI_SUBCOMMAND_HPP

#include <string>
#include <vector>

namespace ronny::cli {

struct Subcommand {
    const char *name;    // "decode"
    const char *usage;   // "decode [--dialect 2015] FILE"
    const char *summary; // one line for `ronny --help`
    // args excludes the program and the command name. Returns the exit status.
    int (*run)(const std::vector<std::string> &args);
};

// Every subcommand, in the order `ronny --help` lists them.
const std::vector<Subcommand> &subcommands();

} // namespace ronny::cli

#endif
