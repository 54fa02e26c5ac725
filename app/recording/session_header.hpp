// The header of a session file: who wrote it, when the session started and
// which link it recorded.
#ifndef RONNY_RECORDING_SESSION_HEADER_HPP
#define RONNY_RECORDING_SESSION_HEADER_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <cstddef>
#include <utility>
#include <vector>

#include "protocol/ronny_protocol.h"
#include "recording/format.hpp"

namespace ronny::recording {

struct SessionHeader {
    uint16_t formatVersion = format::kVersion;
    std::string appVersion; // the writing program's version, e.g. "0.1.0"
    int64_t startUnixUs = 0; // wall-clock session start, microseconds since 1970 UTC (0: unknown)
    std::string link;        // the kind of link: "serial", "simulator", ...
    // The link's settings in the order they were given, e.g. {"port", "/dev/rfcomm0"},
    // {"baud", "115200"}, {"dialect", "2015"}.
    std::vector<std::pair<std::string, std::string>> linkSettings;

    // The value of a link setting, if present.
    std::optional<std::string> setting(const std::string &key) const;
    // The protocol dialect the recorded robot spoke (its "dialect" setting;
    // the standard one unless it says 2015).
    ronny_dialect dialect() const;
    // Whether the bytes crossed a wire (a serial link), where they may have
    // been damaged on the way; the simulated robot's never did.
    bool crossedAWire() const { return link == "serial"; }
};

// The header's bytes as the file stores them: the block (magic, version,
// body, CRC) once for version 1, twice from version 2 on.
// Throws std::invalid_argument when a text cannot be stored: a key with '=',
// or any text with a line break or a NUL byte, or a body above the size limit.
std::vector<uint8_t> encodeHeader(const SessionHeader &header, uint16_t version = format::kVersion);

// A value of an intact header that could not be read (a start_time that is
// no time): the header is used without it, and readers say so as damage.
struct HeaderWarning {
    uint64_t at = 0;    // offset of its line within the header block
    std::string reason; // "the start_time \"...\" is not a time ..."
};

// What the bytes at some position hold: one intact header block, or not.
struct HeaderScan {
    enum class Status { Complete, Invalid, NeedMore };
    Status status = Status::NeedMore;
    std::size_t size = 0;  // bytes of the block (Complete)
    std::string reason;    // for Invalid
    uint64_t reasonAt = 0; // offset of the fault within the block (Invalid)
    bool newerVersion = false;  // Invalid only because this program is too old
    std::optional<SessionHeader> header; // for Complete
    std::optional<HeaderWarning> warning; // for Complete: a value left unread
};

// Whether data starts with the magic, give or take format::kMagicBytesMayDiffer
// bytes (of those present).
bool startsWithMagic(const uint8_t *data, std::size_t available);

// Examines the header block that would start at data[0].
HeaderScan scanHeaderBlock(const uint8_t *data, std::size_t available);

// The header body's "key=value" lines -> the fields. Unknown keys are ignored
// (newer writers may add some); nothing when the text is malformed. A
// start_time that is no time leaves startUnixUs 0 (unknown) and is described
// in *warning (its `at` within the body) when given: every record of such a
// file is intact, and it stays readable.
std::optional<SessionHeader> parseHeaderBody(const std::string &body, uint16_t formatVersion,
                                             HeaderWarning *warning = nullptr);

} // namespace ronny::recording

#endif
