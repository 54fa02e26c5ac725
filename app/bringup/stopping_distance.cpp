#include "bringup/stopping_distance.hpp"

#include "bringup/fixed_point.hpp"

namespace ronny::bringup {

void StoppingDistance::onOdometry(uint64_t timeUs, int distanceMm)
{
    if (!stopUs_ || timeUs <= *stopUs_) {
        if (!before_.empty() && before_.back().timeUs == timeUs)
            before_.back().mm += distanceMm;
        else
            before_.push_back({timeUs, distanceMm});
        // Keep the oldest sample that still opens a full window.
        while (before_.size() > 2 && before_.back().timeUs - before_[1].timeUs >= kSpeedWindowUs)
            before_.pop_front();
        return;
    }
    if (settled_)
        return;
    travelAfterMm_ += distanceMm;
    if (distanceMm != 0)
        lastTravelUs_ = timeUs;
    onTime(timeUs);
}

void StoppingDistance::onStop(uint64_t timeUs)
{
    if (!stopUs_) {
        stopUs_ = timeUs;
        lastTravelUs_ = timeUs;
    }
}

void StoppingDistance::onTime(uint64_t timeUs)
{
    if (stopUs_ && timeUs >= lastTravelUs_ + kStillUs)
        settled_ = true;
}

// The travel of every sample but the oldest, over the time since it.
static int64_t windowTravelMm(const std::deque<StoppingDistanceSample> &samples)
{
    int64_t mm = 0;
    for (size_t index = 1; index < samples.size(); ++index)
        mm += samples[index].mm;
    return mm;
}

int StoppingDistance::speedMmPerS() const
{
    if (before_.size() < 2)
        return 0;
    const auto spanUs = static_cast<int64_t>(before_.back().timeUs - before_.front().timeUs);
    return static_cast<int>(roundedRatio(windowTravelMm(before_) * 1'000'000, spanUs));
}

std::optional<int> StoppingDistance::stoppingMm() const
{
    if (!settled() || before_.size() < 2 || windowTravelMm(before_) <= 0)
        return std::nullopt;
    const auto spanUs = static_cast<int64_t>(before_.back().timeUs - before_.front().timeUs);
    const auto beforeStopMm =
        roundedRatio(windowTravelMm(before_) * static_cast<int64_t>(*stopUs_ - before_.back().timeUs), spanUs);
    return static_cast<int>(travelAfterMm_ - beforeStopMm);
}

} // namespace ronny::bringup
