#include "cli/stream_args.hpp"

#include <cstdio>

namespace ronny::cli {

std::optional<ronny_dialect> parseDialect(const std::string &word)
{
    if (word == "2015")
        return RONNY_DIALECT_2015;
    if (word == "standard")
        return RONNY_DIALECT_STANDARD;
    return std::nullopt;
}

std::string streamUsage(const char *command)
{
    return std::string("usage: ronny ") + command + " [--dialect standard|2015] FILE|-\n";
}

namespace {
std::optional<StreamArgs> fail(const char *command, const std::string &why)
{
    std::fprintf(stderr, "ronny %s: %s\n%s", command, why.c_str(), streamUsage(command).c_str());
    return std::nullopt;
}
} // namespace

std::optional<StreamArgs> parseStreamArgs(const std::vector<std::string> &args, const char *command)
{
    StreamArgs parsed;
    bool haveFile = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        std::string value;
        if (arg == "--dialect") {
            if (i + 1 >= args.size())
                return fail(command, "--dialect needs a value");
            value = args[++i];
        } else if (arg.rfind("--dialect=", 0) == 0) {
            value = arg.substr(10);
        } else if (arg.size() > 1 && arg[0] == '-') {
            return fail(command, "unknown option " + arg);
        } else if (haveFile) {
            return fail(command, "only one FILE may be given");
        } else {
            parsed.file = arg;
            haveFile = true;
            continue;
        }
        auto dialect = parseDialect(value);
        if (!dialect)
            return fail(command, "unknown dialect \"" + value + "\"");
        parsed.dialect = *dialect;
    }
    if (!haveFile)
        return fail(command, "FILE is missing (use - for standard input)");
    return parsed;
}

} // namespace ronny::cli
