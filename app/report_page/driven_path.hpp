// The path the robot drove during a recording's last mission, for the map
// of the report page: the station's own pose estimate (pose::PoseEstimator,
// the same as the map's path and `ronny export --track`) over every event
// the report's pass reads (mission::followRecording's observer), kept from
// the first phase of the mission the tracker is in. Bounded as the map's
// path is (pose::PoseTrack).
#ifndef RONNY_REPORT_PAGE_DRIVEN_PATH_HPP
#define RONNY_REPORT_PAGE_DRIVEN_PATH_HPP

#include <cstdint>
#include <optional>

#include "mission/mission_tracker.hpp"
#include "pose/pose_estimator.hpp"
#include "pose/pose_track.hpp"
#include "recording/timed_event.hpp"

namespace ronny::report_page {

class DrivenPath {
public:
    // Follows `tracker`'s missions: a new mission starts the path afresh.
    // `speedChecked`: the speeds are checked for bytes that crossed a wire
    // (a serial link's recording), as the station and `ronny export
    // --track` do; the in-process simulator's may run faster than real time.
    DrivenPath(const mission::MissionTracker &tracker, bool speedChecked);

    // Every event of the recording, just after the tracker took it.
    void add(const recording::TimedEvent &event);

    const pose::PoseTrack &track() const { return track_; }

private:
    const mission::MissionTracker &tracker_;
    pose::PoseEstimator estimator_;
    pose::PoseTrack track_;
    std::optional<uint64_t> missionFirstSeenUs_;
};

} // namespace ronny::report_page

#endif
