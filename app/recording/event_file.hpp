// A whole recording file decoded as timed events, record by record as it is
// read (memory stays the same whatever the file's size), in the dialect its
// header names: for what analyses a finished session (the scored test run,
// the runs side by side) rather than plays it.
#ifndef RONNY_RECORDING_EVENT_FILE_HPP
#define RONNY_RECORDING_EVENT_FILE_HPP

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "recording/session_header.hpp"
#include "recording/timed_event.hpp"

namespace ronny::recording {

struct EventFileResult {
    std::optional<SessionHeader> header; // missing when the file is no readable recording
    // Why the file cannot be read, or the first damage found; empty when none.
    std::string problem;
    uint64_t damageCount = 0;
    uint64_t events = 0;
    bool stopped = false; // onEvent asked to stop
};

// Calls onEvent for every event of the file in order; onEvent returns false
// to stop reading. Never throws for the file's sake: what is wrong is in the
// result.
EventFileResult readEventFile(const std::string &path, const std::function<bool(const TimedEvent &)> &onEvent);

// The dialect a recording's header names ("dialect=2015"), standard otherwise.
ronny_dialect dialectOf(const SessionHeader &header);

} // namespace ronny::recording

#endif
