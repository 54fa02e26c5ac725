// The CSV of runs set side by side: one row per reading of each run, on the
// common time axis (seconds since the run's start button), with the run's
// regulator settings, the regulator's error and the five IR distances
// (out-of-range readings are empty cells, as in `ronny export --csv`).
#ifndef RONNY_RUNSCORE_OVERLAY_CSV_HPP
#define RONNY_RUNSCORE_OVERLAY_CSV_HPP

#include <ostream>
#include <string>
#include <vector>

#include "runscore/run_trace.hpp"

namespace ronny::runscore {

struct NamedTrace {
    std::string name; // the recording's file name
    const RunTrace *trace = nullptr;
};

// The header line and every run's rows; false when the stream failed.
bool writeOverlayCsv(std::ostream &out, const std::vector<NamedTrace> &runs);

} // namespace ronny::runscore

#endif
