#include "runscore/straight_finder.hpp"

#include <cstdlib>

namespace ronny::runscore {

std::optional<uint64_t> StraightFinder::openSinceUs() const
{
    return open_ ? std::optional<uint64_t>(open_->stretch.beginUs) : std::nullopt;
}

std::optional<Stretch> StraightFinder::close()
{
    std::optional<Stretch> done;
    if (open_ && open_->stretch.lengthMm >= kMinLengthMm) {
        done = open_->stretch;
    }
    open_.reset();
    return done;
}

void StraightFinder::begin(uint64_t timeUs, int distanceMm, int rotationDeg)
{
    Open started;
    started.stretch.beginUs = timeUs;
    started.stretch.endUs = timeUs;
    started.stretch.lengthMm = distanceMm;
    started.lengthToNowMm = distanceMm;
    started.headingDeg = headingDeg_ - rotationDeg; // the heading it moved off with
    open_ = started;
}

std::optional<Stretch> StraightFinder::odometry(uint64_t timeUs, int distanceMm, int rotationDeg)
{
    std::optional<Stretch> done = tick(timeUs);
    lastOdometryUs_ = timeUs;
    headingDeg_ += rotationDeg;
    if (distanceMm < 0) {
        // Reversing: never part of a straight.
        if (auto ended = close()) {
            done = ended;
        }
        return done;
    }
    if (!open_) {
        if (distanceMm > 0 && std::abs(rotationDeg) <= kStraightDeg) {
            begin(timeUs, distanceMm, rotationDeg);
        }
        return done;
    }
    open_->lengthToNowMm += distanceMm;
    if (std::abs(headingDeg_ - open_->headingDeg) <= kStraightDeg) {
        // Still on the line: the stretch reaches here.
        open_->stretch.endUs = timeUs;
        open_->stretch.lengthMm = open_->lengthToNowMm;
        return done;
    }
    // Out of the band: a turn. The stretch ends at its last odometry
    // within the band.
    if (auto ended = close()) {
        done = ended;
    }
    return done;
}

std::optional<Stretch> StraightFinder::tick(uint64_t timeUs)
{
    if (open_ && lastOdometryUs_ && timeUs > *lastOdometryUs_ && timeUs - *lastOdometryUs_ >= kStillUs) {
        return close();
    }
    return std::nullopt;
}

std::optional<Stretch> StraightFinder::finish() { return close(); }

} // namespace ronny::runscore
