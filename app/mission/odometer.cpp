#include "mission/odometer.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::mission {

void Odometer::add(uint64_t timeUs, int distanceMm, uint64_t longestRelayUs)
{
    total_ += distanceMm;
    // Messages of one record share its time: one sample.
    if (!samples_.empty() && samples_.back().timeUs >= timeUs) {
        samples_.back().totalMm = total_;
        samples_.back().stepMm += distanceMm;
        return;
    }
    const uint64_t earliest = timeUs > longestRelayUs ? timeUs - longestRelayUs : 0;
    const uint64_t movingFrom = samples_.empty() ? earliest : std::max(samples_.back().timeUs, earliest);
    samples_.push_back({timeUs, movingFrom, total_, static_cast<double>(distanceMm)});
    if (samples_.size() > kKeptMessages)
        samples_.pop_front();
}

std::optional<double> Odometer::distanceAt(uint64_t timeUs) const
{
    const auto next = std::find_if(samples_.begin(), samples_.end(), [timeUs](const Sample &s) { return s.timeUs >= timeUs; });
    if (next == samples_.end())
        return std::nullopt;
    const double before = next->totalMm - next->stepMm;
    if (timeUs <= next->movingFromUs)
        return before;
    const double fraction = static_cast<double>(timeUs - next->movingFromUs) /
                            static_cast<double>(next->timeUs - next->movingFromUs);
    return before + next->stepMm * fraction;
}

std::optional<uint64_t> Odometer::timeWhen(double mm, uint64_t afterUs) const
{
    for (const Sample &s : samples_) {
        if (s.timeUs < afterUs || s.totalMm < mm)
            continue;
        const double before = s.totalMm - s.stepMm;
        if (s.stepMm <= 0 || before >= mm)
            return std::max(s.movingFromUs, afterUs);
        const double fraction = (mm - before) / s.stepMm;
        const double span = static_cast<double>(s.timeUs - s.movingFromUs);
        return std::max(s.movingFromUs + static_cast<uint64_t>(std::llround(span * fraction)), afterUs);
    }
    return std::nullopt;
}

std::optional<uint64_t> Odometer::lastTimeAtMost(double mm, uint64_t beforeUs) const
{
    for (std::size_t i = samples_.size(); i-- > 0;) {
        const Sample &s = samples_[i];
        if (s.movingFromUs >= beforeUs)
            continue;
        const double before = s.totalMm - s.stepMm;
        if (s.totalMm <= mm) {
            // Still at most mm until the next message's motion began.
            const uint64_t until = i + 1 < samples_.size() ? samples_[i + 1].movingFromUs : s.timeUs;
            return std::min(std::max(until, s.timeUs), beforeUs);
        }
        if (before <= mm) {
            const double fraction = (mm - before) / s.stepMm;
            const double span = static_cast<double>(s.timeUs - s.movingFromUs);
            return std::min(s.movingFromUs + static_cast<uint64_t>(std::llround(span * fraction)), beforeUs);
        }
    }
    return std::nullopt;
}

std::optional<uint64_t> Odometer::driveBegan(uint64_t timeUs) const
{
    const auto moving = [](const Sample &s) {
        const double seconds = static_cast<double>(s.timeUs - s.movingFromUs) / 1e6;
        return seconds > 0 && std::abs(s.stepMm) / seconds >= kMovingMmPerS;
    };
    std::size_t i = samples_.size();
    while (i > 0 && samples_[i - 1].movingFromUs >= timeUs)
        --i; // messages after timeUs
    for (; i > 0; --i) {
        const Sample &s = samples_[i - 1];
        if (!moving(s))
            return i < samples_.size() ? samples_[i].movingFromUs : s.timeUs;
        if (i >= 2 && s.movingFromUs > samples_[i - 2].timeUs)
            return s.movingFromUs; // it came after a pause
    }
    return std::nullopt;
}

void Odometer::clear()
{
    samples_.clear();
    total_ = 0;
}

} // namespace ronny::mission
