// The -h and --help of a subcommand.
#ifndef RONNY_CLI_HELP_ARGUMENT_HPP
#define RONNY_CLI_HELP_ARGUMENT_HPP

#include <string>
#include <vector>

namespace ronny::cli {

// Whether the arguments ask for help alone (-h or --help); prints `usage` then.
bool printedHelp(const std::vector<std::string> &args, const char *usage);

} // namespace ronny::cli

#endif
