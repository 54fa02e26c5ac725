// The -h and --help of a subcommand.
#ifndef RONNY_CLI_HELP_ARGUMENT_HPP
#define RONNY_CLI_HELP_ARGUMENT_HPP

#include <optional>
#include <string>
#include <vector>

namespace ronny::cli {

// When the arguments ask for help alone (-h or --help): prints `usage` on
// stdout and gives the exit status, 0, or 1 (after saying why) when the help
// could not be written (`ronny sim --help > /dev/full`). Nothing otherwise.
std::optional<int> answerHelp(const std::vector<std::string> &args, const char *command, const std::string &usage);

} // namespace ronny::cli

#endif
