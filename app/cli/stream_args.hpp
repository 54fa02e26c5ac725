// The arguments shared by the protocol commands: [--dialect 2015] FILE|-
#ifndef RONNY_CLI_STREAM_ARGS_HPP
#define RONNY_CLI_STREAM_ARGS_HPP

#include <optional>
#include <string>
#include <vector>

#include "protocol/ronny_protocol.h"

namespace ronny::cli {

struct StreamArgs {
    ronny_dialect dialect = RONNY_DIALECT_STANDARD;
    std::string file; // a path or "-"
};

// "standard" and "2015"; nothing for any other word.
std::optional<ronny_dialect> parseDialect(const std::string &word);

// "usage: ronny COMMAND [--dialect standard|2015] FILE|-\n"
std::string streamUsage(const char *command);

// Parses the arguments, or prints what is wrong (naming the command) to
// stderr and returns nothing.
std::optional<StreamArgs> parseStreamArgs(const std::vector<std::string> &args,
                                          const char *command);

} // namespace ronny::cli

#endif
