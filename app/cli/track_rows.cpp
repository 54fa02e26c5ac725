#include "cli/track_rows.hpp"

#include <cstdio>

#include "cli/csv_rows.hpp"

namespace ronny::cli {

TrackRows::TrackRows(bool speedChecked) { estimator_.setSpeedChecked(speedChecked); }

std::string TrackRows::header() { return "time_s,x_mm,y_mm,heading_deg,source\n"; }

std::uint64_t TrackRows::suspect() const
{
    return estimator_.counters().suspectPositions + estimator_.counters().suspectOdometry;
}

void TrackRows::add(const recording::TimedEvent &timed, std::string &text)
{
    if (timed.direction != recording::Direction::Received || timed.event.isError)
        return;
    const double seconds = static_cast<double>(timed.timeUs) / 1e6;
    if (!estimator_.apply(timed.event.message, seconds).poseChanged || !estimator_.pose())
        return;
    const pose::Pose &pose = *estimator_.pose();
    char cells[96];
    std::snprintf(cells, sizeof cells, ",%.1f,%.1f,", pose.xMm, pose.yMm);
    text += csvTime(timed.timeUs) + cells;
    if (pose.headingDeg) {
        std::snprintf(cells, sizeof cells, "%.1f", *pose.headingDeg);
        text += cells;
    }
    text += ",";
    text += pose::poseSourceName(pose.positionSource);
    text += "\n";
    ++rows_;
}

} // namespace ronny::cli
