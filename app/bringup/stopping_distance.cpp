#include "bringup/stopping_distance.hpp"

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

void StoppingDistance::onOdometry(uint64_t timeUs, int distanceMm)
{
    if (!stopUs_) {
        previousUs_ = lastUs_;
        lastUs_ = timeUs;
        lastMm_ = distanceMm;
        ++relaysBefore_;
        return;
    }
    travelAfterMm_ += distanceMm;
    stillRelays_ = distanceMm == 0 ? stillRelays_ + 1 : 0;
}

void StoppingDistance::onStop(uint64_t timeUs)
{
    if (!stopUs_)
        stopUs_ = timeUs;
}

int StoppingDistance::speedMmPerS() const
{
    if (relaysBefore_ < 2 || lastUs_ <= previousUs_)
        return 0;
    return static_cast<int>(roundedRatio(int64_t{lastMm_} * 1'000'000, static_cast<int64_t>(lastUs_ - previousUs_)));
}

std::optional<int> StoppingDistance::stoppingMm() const
{
    if (!settled() || relaysBefore_ < 2 || lastUs_ <= previousUs_ || lastMm_ <= 0)
        return std::nullopt;
    const auto beforeStopMm = roundedRatio(int64_t{lastMm_} * static_cast<int64_t>(*stopUs_ - lastUs_),
                                           static_cast<int64_t>(lastUs_ - previousUs_));
    return static_cast<int>(travelAfterMm_ - beforeStopMm);
}

} // namespace ronny::bringup
