// The one place where the station works out where the robot is (the map's
// marker and path, the sensor panel's heading, the station's own mapping,
// `ronny export --track`): fed the messages the robot sent, in order, with
// their session times.
//
// - A 0x30 position puts the robot in the reported square: at its centre,
//   or, when odometry tells how far into it the robot came, there along the
//   way it came and on the square's middle line across it (the control unit
//   reports a square when it has driven to its centre, or as it enters it to
//   take a corner on an arc). The first report of a mission, the start
//   square, comes facing north; any other first report has no heading until
//   the robot moves to the next square.
// - 0x41 odometry moves it between positions along the arc it drove:
//   distance along the heading, turning by the rotation. In manual mode the
//   control unit reports no positions, so this is all there is (dead
//   reckoning from the last known position).
// - The 2015 robot's one-byte odometry has no rotation: in autonomous mode
//   the robot only turns at square centres, so the heading of the last move
//   between two positions carries it on; in manual mode it may turn at any
//   time, so once it drives there its heading and position are unknown.
// - A reported mode starts the robot afresh: the same mode again (the control
//   unit reports it at power-on and when the start button begins a mission),
//   the first of a session, or a change followed by the control unit's
//   regulator report (which comes with the mode at power-on and at a start,
//   not after a flip of the switch) put it in the start area facing north,
//   where every run begins; a flip of the switch leaves it where it is.
//   Either way the path is broken there, as at a new session (startSession).
// - Impossible input is refused, counted and named (a suspect frame): a
//   position outside the 33 x 33 map or outside any maze (map_area.hpp),
//   a position or odometry beyond the robot's speed (speed_limits.hpp; only
//   for bytes that crossed a wire), odometry that would take the robot out of
//   any maze (odometry with no position ever, say). So the estimate never
//   leaves the maze.
// Qt-free, so that the station and the `ronny` tool compute the same track.
// docs/pose-estimation.md has the rules and the error budget.
#ifndef RONNY_POSE_POSE_ESTIMATOR_HPP
#define RONNY_POSE_POSE_ESTIMATOR_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "pose/pose.hpp"
#include "pose/speed_limits.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::pose {

class PoseEstimator {
public:
    // A heading from odometry within this of the compass direction of the
    // last move between two positions goes this share of the way towards it
    // (the robot drives the middle of a corridor, held parallel to its walls).
    static constexpr double kAnchorHeadingWithinDeg = 15.0;
    static constexpr double kAnchorShare = 0.25;
    // A pose this far from the previous one is not joined to it by the path.
    static constexpr double kPathBreakMm = 600.0;
    // A regulator report this soon after a change of mode means the control
    // unit started afresh (power-on, a reset) with its switch the other way.
    static constexpr double kRestartReportWithinS = 0.2;

    struct Counters {
        std::uint64_t suspectPositions = 0;
        std::uint64_t suspectOdometry = 0;
        std::uint64_t restarts = 0; // reported modes that put the robot in the start area
    };

    // What one message did: whether the pose changed, and why it was
    // refused when it was (then nothing changed).
    struct Verdict {
        bool poseChanged = false;
        std::string suspect;
    };

    // Whether speeds are checked against session time (the default). Only
    // bytes that crossed a wire need it: the in-process simulated robot may
    // run faster than real time.
    void setSpeedChecked(bool checked) { speedChecked_ = checked; }

    // One message the robot sent, received at session time `timeS`.
    Verdict apply(const ronny::Message &message, double timeS);

    // A new session (or a replay back at its start): nothing is known.
    void startSession();

    // Empty until the first position, odometry or mode report.
    const std::optional<Pose> &pose() const { return pose_; }
    // Changes whenever the path must not join the pose to the one before.
    std::uint64_t segment() const { return segment_; }
    const Counters &counters() const { return counters_; }

private:
    enum class Mode { Unknown, Autonomous, Manual };

    Verdict applyPosition(int x, int y, double timeS);
    Verdict applyOdometry(double distanceMm, double rotationDeg, double timeS);
    Verdict applyDistanceOnly(double distanceMm, double timeS);
    Verdict applyMode(Mode mode, double timeS);
    Verdict applyRegulatorReport(double timeS);
    // The pose odometry starts from: the current one, or the start area.
    Pose base(double timeS) const;
    std::optional<double> headingAtPosition(const std::optional<double> &compass,
                                            const std::optional<double> &current) const;
    // Where in a reported square the robot is, given the compass direction
    // it travels (if known).
    std::pair<double, double> placeInSquare(MapSquare square, const std::optional<double> &travel) const;
    bool refuseOdometry(double distanceMm, double rotationDeg, double timeS, Verdict &verdict);
    void setPose(const Pose &pose);
    void restartInStartArea(double timeS);

    bool speedChecked_ = true;
    Mode mode_ = Mode::Unknown;
    std::optional<Pose> pose_;
    std::optional<MapSquare> lastPosition_;
    double lastPositionS_ = 0.0;
    bool rotationReported_ = false; // standard odometry seen: its heading is the robot's
    // What the robot has most likely turned beyond what the odometry said:
    // the sensor unit sends a message per 5 encoder ticks, so the last ticks
    // of a turn wait in it. Part of pose_.headingDeg, not of the odometry's
    // sum.
    double unsentTurnDeg_ = 0.0;
    // When the last mode report that was a change came (until the next
    // message says whether it was a restart).
    std::optional<double> switchedAtS_;
    OdometryBudget budget_;
    std::uint64_t segment_ = 0;
    Counters counters_;
};

} // namespace ronny::pose

#endif
