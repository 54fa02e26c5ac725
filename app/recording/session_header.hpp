// The header of a session file: who wrote it, when the session started and
// which link it recorded.
#ifndef RONNY_RECORDING_SESSION_HEADER_HPP
#define RONNY_RECORDING_SESSION_HEADER_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "recording/format.hpp"

namespace ronny::recording {

struct SessionHeader {
    uint16_t formatVersion = format::kVersion;
    std::string appVersion; // the writing program's version, e.g. "0.1.0"
    int64_t startUnixUs = 0; // wall-clock session start, microseconds since 1970 UTC
    std::string link;        // the kind of link: "serial", "simulator", ...
    // The link's settings in the order they were given, e.g. {"port", "/dev/rfcomm0"},
    // {"baud", "115200"}, {"dialect", "2015"}.
    std::vector<std::pair<std::string, std::string>> linkSettings;

    // The value of a link setting, if present.
    std::optional<std::string> setting(const std::string &key) const;
};

// The header's bytes as the file stores them: magic, version, body, CRC.
// Throws std::invalid_argument when a text cannot be stored: a key with '=',
// or any text with a line break or a NUL byte, or a body above the size limit.
std::vector<uint8_t> encodeHeader(const SessionHeader &header);

// The header body's "key=value" lines -> the fields. Unknown keys are ignored
// (newer writers may add some); nothing when a known value is malformed.
std::optional<SessionHeader> parseHeaderBody(const std::string &body, uint16_t formatVersion);

} // namespace ronny::recording

#endif
