// The mission report of one recording, read once: the judge's inputs and
// the maze's drivable squares into a tracker, every record through it
// (mission::followRecording) and through the wall-following score
// (runscore), the driven path from the same pass, and the mission::Report
// built from it. What `ronny report` and the station's report of a
// recording both read a file with, so both say the same.
#ifndef RONNY_REPORT_PAGE_RECORDING_REPORT_HPP
#define RONNY_REPORT_PAGE_RECORDING_REPORT_HPP

#include <optional>
#include <string>

#include "mission/report.hpp"
#include "pose/pose_track.hpp"
#include "recording/record_stream.hpp"

namespace ronny::report_page {

struct RecordingReport {
    mission::Report report;
    mission::FollowedRecording followed;
    pose::PoseTrack path; // the last mission's, as driven
};

struct ReportInputs {
    mission::JudgeInputs judge;
    std::optional<int> squaresDrivable;   // the maze's, when known
    std::optional<ronny_dialect> dialect; // empty: the recording's own
};

// Reads `stream` (its header read or not) to its end.
RecordingReport reportOfRecording(recording::RecordStream &stream, const std::string &fileName,
                                  const ReportInputs &inputs, const std::string &reportVersion);

} // namespace ronny::report_page

#endif
