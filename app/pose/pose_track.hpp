// The path the robot's pose has taken, for the map to draw: points in the
// map frame (pose.hpp), in runs that the path joins with lines and never
// joins to each other (a new session, a restarted robot, a jump).
//
// Bounded like every other history (docs/architecture.md, "Limits"): a
// point closer than kMinSpacingMm to the last one of its run is not kept,
// and when kBudget points are kept, the older three quarters are thinned to
// every other point (the first and last point of every run stay), so the
// recent path keeps its detail and the old one its shape; should that not
// make room (a flood of short runs), the oldest runs go. The recording keeps
// every message regardless.
#ifndef RONNY_POSE_POSE_TRACK_HPP
#define RONNY_POSE_POSE_TRACK_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ronny::pose {

class PoseTrack {
public:
    static constexpr std::size_t kBudget = 16384;
    static constexpr double kMinSpacingMm = 10.0;

    struct Point {
        float xMm;
        float yMm;
    };

    // Adds a point to the run `segment` names: a new run when the segment
    // differs from the last point's. False when the point was not kept (too
    // close to the last).
    bool add(double xMm, double yMm, std::uint64_t segment);
    void clear();

    const std::vector<Point> &points() const { return points_; }
    // Where each run begins in points(), in order.
    const std::vector<std::size_t> &runStarts() const { return runStarts_; }
    std::size_t runCount() const { return runStarts_.size(); }
    // The points of run `run`: [runBegin, runEnd).
    std::size_t runBegin(std::size_t run) const { return runStarts_[run]; }
    std::size_t runEnd(std::size_t run) const;
    // Counts every change: points added, a thinning, a clear.
    std::uint64_t revision() const { return revision_; }
    // Counts thinnings, clears and dropped points: a drawing of the old
    // points is out of date.
    std::uint64_t reshapes() const { return reshapes_; }
    // Every point ever kept, thinned away or not (for the bench and tests).
    std::uint64_t kept() const { return kept_; }

private:
    void thin();
    void dropOldestRunsBeyond(std::size_t count);

    std::vector<Point> points_;
    std::vector<std::size_t> runStarts_;
    std::uint64_t lastSegment_ = 0;
    std::uint64_t revision_ = 0;
    std::uint64_t reshapes_ = 0;
    std::uint64_t kept_ = 0;
};

} // namespace ronny::pose

#endif
