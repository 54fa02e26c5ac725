// One JSON line of `ronny decode`'s output back to its bytes (what `ronny
// encode` does per line): a message, or an error line's byte.
#ifndef RONNY_CLI_JSON_LINE_HPP
#define RONNY_CLI_JSON_LINE_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "protocol/ronny_message.hpp"

namespace ronny::cli {

// Throws std::invalid_argument saying why the line cannot be encoded; never
// anything else, whatever the line holds.
std::vector<uint8_t> encodeJsonLine(const std::string &line, ronny_dialect dialect);

} // namespace ronny::cli

#endif
