#include "pose/pose_track.hpp"

#include <cmath>

namespace ronny::pose {

std::size_t PoseTrack::runEnd(std::size_t run) const
{
    return run + 1 < runStarts_.size() ? runStarts_[run + 1] : points_.size();
}

bool PoseTrack::add(double xMm, double yMm, std::uint64_t segment)
{
    const bool newRun = points_.empty() || segment != lastSegment_;
    if (!newRun) {
        const Point &last = points_.back();
        if (std::hypot(xMm - last.xMm, yMm - last.yMm) < kMinSpacingMm) {
            return false;
        }
    }
    if (newRun) {
        // A run of one point draws nothing: the new run takes its place.
        if (!runStarts_.empty() && runStarts_.back() + 1 == points_.size()) {
            points_.pop_back();
            runStarts_.pop_back();
            ++reshapes_;
        }
        runStarts_.push_back(points_.size());
        lastSegment_ = segment;
    }
    points_.push_back({static_cast<float>(xMm), static_cast<float>(yMm)});
    ++kept_;
    ++revision_;
    if (points_.size() >= kBudget) {
        thin();
    }
    return true;
}

void PoseTrack::clear()
{
    points_.clear();
    runStarts_.clear();
    ++revision_;
    ++reshapes_;
}

void PoseTrack::thin()
{
    // The older three quarters lose every other point but the ends of their
    // runs; the newest quarter stays as it is. Each thinning keeps about 5/8
    // of the budget, so it runs once per 3/8 of the budget added: a constant
    // cost per point.
    const std::size_t old = points_.size() - points_.size() / 4;
    std::vector<Point> points;
    std::vector<std::size_t> starts;
    points.reserve(kBudget);
    starts.reserve(runStarts_.size());
    std::size_t run = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const bool first = run < runStarts_.size() && runStarts_[run] == i;
        if (first) {
            starts.push_back(points.size());
            ++run;
        }
        const bool last = i + 1 == points_.size() || (run < runStarts_.size() && runStarts_[run] == i + 1);
        const std::size_t indexInRun = i - runStarts_[run - 1];
        if (i >= old || first || last || indexInRun % 2 == 0) {
            points.push_back(points_[i]);
        }
    }
    points_ = std::move(points);
    runStarts_ = std::move(starts);
    dropOldestRunsBeyond(kBudget - kBudget * 3 / 8);
    ++revision_;
    ++reshapes_;
}

void PoseTrack::dropOldestRunsBeyond(std::size_t count)
{
    // Runs of two points keep both ends when thinned: a flood of short runs
    // (restarts, jumps) is bounded by giving up the oldest of them.
    std::size_t drop = 0;
    while (drop + 1 < runStarts_.size() && points_.size() - runStarts_[drop] > count) {
        ++drop;
    }
    if (drop == 0) {
        return;
    }
    const std::size_t firstKept = runStarts_[drop];
    points_.erase(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(firstKept));
    runStarts_.erase(runStarts_.begin(), runStarts_.begin() + static_cast<std::ptrdiff_t>(drop));
    for (std::size_t &start : runStarts_) {
        start -= firstKept;
    }
}

} // namespace ronny::pose
