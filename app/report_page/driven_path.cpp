#include "report_page/driven_path.hpp"

namespace ronny::report_page {

DrivenPath::DrivenPath(const mission::MissionTracker &tracker, bool speedChecked) : tracker_(tracker)
{
    estimator_.setSpeedChecked(speedChecked);
}

void DrivenPath::add(const recording::TimedEvent &timed)
{
    if (timed.direction != recording::Direction::Received || timed.event.isError) {
        return;
    }
    const mission::Mission *mission = tracker_.currentMission();
    const std::optional<uint64_t> firstSeen =
        mission ? std::optional<uint64_t>(mission->firstSeenUs) : std::nullopt;
    if (firstSeen != missionFirstSeenUs_) {
        track_.clear();
        missionFirstSeenUs_ = firstSeen;
    }
    const pose::PoseEstimator::Verdict verdict =
        estimator_.apply(timed.event.message, static_cast<double>(timed.timeUs) / 1e6);
    if (verdict.poseChanged && estimator_.pose()) {
        track_.add(estimator_.pose()->xMm, estimator_.pose()->yMm, estimator_.segment());
    }
}

} // namespace ronny::report_page
