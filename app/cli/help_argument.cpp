#include "cli/help_argument.hpp"

#include <cstdio>

namespace ronny::cli {

bool printedHelp(const std::vector<std::string> &args, const char *usage)
{
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::fputs(usage, stdout);
        return true;
    }
    return false;
}

} // namespace ronny::cli
