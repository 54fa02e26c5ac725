#include "command.hpp"

namespace ronny::cli {

int runDecode(const std::vector<std::string> &args);
int runEncode(const std::vector<std::string> &args);

const std::vector<Command> &commands()
{
    static const std::vector<Command> list = {
        {"decode", "decode [--dialect 2015] FILE|-",
         "decode a byte stream into JSON lines (messages and errors)", runDecode},
        {"encode", "encode [--dialect 2015] FILE|-",
         "encode JSON lines (as decode prints them) into bytes on stdout", runEncode},
    };
    return list;
}

} // namespace ronny::cli
