// What a list of sessions shows of a file, read without reading the file:
// its header from the start and its last record from the end (at most the
// header's bytes and the last two records' worth), so listing a folder of
// long or damaged sessions takes the same short time as listing short ones.
#ifndef RONNY_RECORDING_SESSION_SUMMARY_HPP
#define RONNY_RECORDING_SESSION_SUMMARY_HPP

#include <cstdint>
#include <optional>
#include <string>

#include "recording/session_header.hpp"

namespace ronny::recording {

struct SessionSummary {
    std::optional<SessionHeader> header; // missing when the file is not a readable recording
    uint64_t fileSize = 0;
    uint64_t durationUs = 0; // time of the last intact record (0 when none was found)
    // Why the file is not readable, or damage seen at its start or its end
    // ("file ends inside a record ..."); empty when none was seen. Damage in
    // the middle shows only when the whole file is read (replay, decode).
    std::string problem;
};

// Never throws: a file that cannot be opened or read gives a summary
// without header whose problem says why (with the system's reason).
SessionSummary readSessionSummary(const std::string &path);

} // namespace ronny::recording

#endif
