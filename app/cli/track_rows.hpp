// The rows of `ronny export --track`: the station's pose estimate for a
// recording (pose::PoseEstimator, the very code behind the station's map
// marker), one row per message that moved or turned it:
//
//   time_s,x_mm,y_mm,heading_deg,source
//
// x and y in the robot's map frame (the centre of map square (x, y) at
// (400 x, 400 y), north decreasing x), the heading in degrees counter-
// clockwise from north (empty when unknown), and where the position came
// from: position, odometry, start area or unknown (docs/pose-estimation.md).
// Fed decoded events as they come, so a recording of any length is exported
// in constant memory.
#ifndef RONNY_CLI_TRACK_ROWS_HPP
#define RONNY_CLI_TRACK_ROWS_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "pose/pose_estimator.hpp"
#include "recording/timed_event.hpp"

namespace ronny::cli {

class TrackRows {
public:
    // `speedChecked`: as the station does for a recording of a serial link.
    explicit TrackRows(bool speedChecked);

    static std::string header();
    // Appends to `text` the row that `timed` makes, if it makes one.
    void add(const recording::TimedEvent &timed, std::string &text);
    std::size_t rows() const { return rows_; }
    // Messages the estimate refused as impossible (the station's suspect frames).
    std::uint64_t suspect() const;

private:
    pose::PoseEstimator estimator_;
    std::size_t rows_ = 0;
};

} // namespace ronny::cli

#endif
