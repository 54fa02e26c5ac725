#include "mission/line_crossing.hpp"

namespace ronny::mission {

void LineCrossing::tape(uint64_t timeUs)
{
    if (!tapeUs_)
        tapeUs_ = timeUs;
}

std::optional<uint64_t> LineCrossing::byTape(const Odometer &odometer) const
{
    if (depthMm_ <= 0)
        return tapeUs_;
    const std::optional<double> atTape = odometer.distanceAt(*tapeUs_);
    if (!atTape)
        return std::nullopt;
    return odometer.timeWhen(*atTape + depthMm_, *tapeUs_);
}

std::optional<uint64_t> LineCrossing::byOdometry(const Odometer &odometer, bool final) const
{
    if (!anchorUs_)
        return std::nullopt;
    const std::optional<double> atCentre = odometer.distanceAt(*anchorUs_);
    if (!atCentre)
        return std::nullopt;
    const double target = *atCentre + kStartSquareCentreToLineMm + depthMm_;
    // Before the robot is well past the line, a tape message may still come.
    if (!final && odometer.totalMm() < target + kTapeGraceMm)
        return std::nullopt;
    return odometer.timeWhen(target, *anchorUs_);
}

std::optional<uint64_t> LineCrossing::crossing(const Odometer &odometer, bool final,
                                               std::optional<uint64_t> latestUs) const
{
    std::optional<uint64_t> at = tapeUs_ ? byTape(odometer) : byOdometry(odometer, final);
    if (at && latestUs && *at > *latestUs)
        at = latestUs;
    if (!at && final)
        at = latestUs;
    return at;
}

} // namespace ronny::mission
