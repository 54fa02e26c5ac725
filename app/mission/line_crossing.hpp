// When the robot crosses the start line on its way out of the maze: the
// judge's two instants (score.hpp). Mapping ends when the robot's centre
// crosses the line after mapping; rescue ends when its whole body is across
// after the delivery. The robot reports neither moment, so the station
// times them from what it does report (docs/mission.md, "The start line"):
//
// - the tape of the start line under the axle (0x42): the tape sensor sits
//   at the axle, so the centre is on the line then (the strip straddles the
//   line; its near edge is a few millimetres early);
// - without a tape message, the odometry from the start square's centre,
//   where the robot stood or passed heading out (its position report of the
//   start square): the line is half a square, 200 mm, ahead of it.
//
// The whole body is across once the centre is one body radius past the
// line: the odometry after the tape, or after the 200 mm, adds that much.
// A tape seen before the odometry has run well past the line wins; the
// odometry alone decides once the robot is far past, or when nothing more
// will come (the phase ended, the recording ended). When neither tells
// (no tape message, odometry in 100 mm steps that a reversal upset), the
// latest moment the crossing can have happened stands in: the robot's
// report that it stopped in the start area.
#ifndef RONNY_MISSION_LINE_CROSSING_HPP
#define RONNY_MISSION_LINE_CROSSING_HPP

#include <cstdint>
#include <optional>

#include "mission/odometer.hpp"

namespace ronny::mission {

// The 2015 robot (docs/reference/2015-system.md section 1): a disc of 127 mm.
constexpr double kBodyRadiusMm = 127.0 / 2.0;
// A square is 400 mm; the start line is the start square's south side.
constexpr double kSquareMm = 400.0;
constexpr double kStartSquareCentreToLineMm = kSquareMm / 2.0;
// How far past the line the odometry must run before it decides without a
// tape message: beyond any odometry error over 200 mm.
constexpr double kTapeGraceMm = 100.0;

class LineCrossing {
public:
    // depthMm: how far past the line the centre must be (0 for mapping,
    // kBodyRadiusMm for the whole body).
    explicit LineCrossing(double depthMm) : depthMm_(depthMm) {}

    // The robot is at the start square's centre, heading out: the latest
    // such position counts.
    void anchor(uint64_t timeUs) { anchorUs_ = timeUs; }
    // The start line's tape under the axle: the first one counts.
    void tape(uint64_t timeUs);

    // The crossing's time once it can be told; `final` when no more
    // messages of this leg will come, with `latestUs` the latest moment it
    // can have happened, if known.
    std::optional<uint64_t> crossing(const Odometer &odometer, bool final,
                                     std::optional<uint64_t> latestUs = std::nullopt) const;

    bool anchored() const { return anchorUs_.has_value(); }
    bool tapeSeen() const { return tapeUs_.has_value(); }

private:
    std::optional<uint64_t> byTape(const Odometer &odometer) const;
    std::optional<uint64_t> byOdometry(const Odometer &odometer, bool final) const;

    double depthMm_;
    std::optional<uint64_t> anchorUs_;
    std::optional<uint64_t> tapeUs_;
};

} // namespace ronny::mission

#endif
