#include "cli/help_argument.hpp"

#include "cli/output.hpp"

namespace ronny::cli {

std::optional<int> answerHelp(const std::vector<std::string> &args, const char *command, const std::string &usage)
{
    if (args.size() != 1 || (args[0] != "--help" && args[0] != "-h"))
        return std::nullopt;
    writeOut(usage);
    return finishOutput(command) ? 0 : 1;
}

} // namespace ronny::cli
