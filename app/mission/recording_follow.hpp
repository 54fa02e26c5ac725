// A recording's missions: every record, in order, through the decoder into
// a MissionTracker, and each damaged stretch of the file onto its timeline
// where it lies (at the time of the first record after it). What `ronny
// report` reads a file with, and what a report of a recording in the
// station reads it with: the same numbers from the same file.
#ifndef RONNY_MISSION_RECORDING_FOLLOW_HPP
#define RONNY_MISSION_RECORDING_FOLLOW_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mission/mission_tracker.hpp"
#include "recording/record_stream.hpp"
#include "recording/session_header.hpp"

namespace ronny::mission {

struct FollowedRecording {
    std::optional<recording::SessionHeader> header; // empty: nothing could be read
    ronny_dialect dialect = RONNY_DIALECT_STANDARD;
    std::vector<recording::Damage> damage;          // the first ones (parser's limit)
    uint64_t damageCount = 0;
    std::size_t records = 0;
    bool readFailed = false;                        // the input could not be read to its end
    std::optional<uint64_t> lengthUs;               // the time of the last record
};

// Called with every decoded event of the recording (both directions), in
// order, just after the tracker took it: what else reads the same pass (the
// report's map path) without reading the file twice.
using EventObserver = std::function<void(const recording::TimedEvent &)>;

// Reads `stream` (its header read or not) to its end into `tracker`, then
// finishes the tracker. `dialect` overrides the header's.
FollowedRecording followRecording(recording::RecordStream &stream, MissionTracker &tracker,
                                  std::optional<ronny_dialect> dialect = std::nullopt,
                                  const EventObserver &alsoEach = {});

} // namespace ronny::mission

#endif
