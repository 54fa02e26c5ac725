// One run as the overlay of runs side by side draws it: every reading the
// robot sent with the regulator's error at it, whether it lay on a scored
// straight, the start button's time to align runs at, the regulator
// settings in force at the start, and the run's score. Built from the
// session's events in order (a recording's, read record by record).
//
// Memory is bounded: kMaxPoints readings (11 hours at the robot's 5 Hz
// relay, about 8 MB); a longer run keeps its first kMaxPoints and says it
// was cut.
#ifndef RONNY_RUNSCORE_RUN_TRACE_HPP
#define RONNY_RUNSCORE_RUN_TRACE_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recording/timed_event.hpp"
#include "runscore/run_scorer.hpp"
#include "runscore/run_start.hpp"

namespace ronny::runscore {

struct TracePoint {
    uint64_t timeUs = 0;
    std::array<uint16_t, RONNY_IR_COUNT> mm{}; // 0x40 order; RONNY_IR_*_RANGE as sent
    WallErrorSample error;
    bool onStraight = false;
};

struct RunTrace {
    std::vector<TracePoint> points;
    std::optional<uint64_t> startUs;      // the start button (run_start.hpp)
    std::optional<RegulatorGains> gains;  // in force at the start (else the first reported)
    bool gainsChanged = false;            // another setting was reported after the start
    ErrorStatistics score;                // every straight's (RunScorer::total)
    bool cut = false;                     // more readings than kMaxPoints

    // Where the time axis of side-by-side runs starts: the start button, or
    // the first reading when none was seen.
    uint64_t alignUs() const;
};

class TraceBuilder {
public:
    static constexpr std::size_t kMaxPoints = 200'000;

    void apply(const recording::TimedEvent &event);
    // The end of the session: the run as it stands.
    RunTrace finish();

private:
    void markStraights();

    RunScorer scorer_;
    RunStart start_;
    RunTrace trace_;
    int straightsMarked_ = 0;
    std::size_t firstUnmarked_ = 0; // points before it lie before every straight to come
};

// The trace of a recording file; `problem` says why it could not be read
// (the trace then holds what came before the damage or nothing).
RunTrace traceOfRecording(const std::string &path, std::string *problem = nullptr);

} // namespace ronny::runscore

#endif
