#include "sim/mission_timeline.hpp"

namespace ronny::sim {

namespace {
// After the control unit says it is finished, let the robot come to rest.
constexpr SimTime kSettleTime = 2 * kSecond;
} // namespace

bool MissionTimeline::pressStartNow(SimTime now)
{
    if (started_ || now < kMissionStartDelay)
        return false;
    started_ = true;
    return true;
}

bool MissionTimeline::over(SimTime now, bool finished)
{
    if (finished && stoppedAt_ == kNever)
        stoppedAt_ = now;
    return now >= limit() || (stoppedAt_ != kNever && now >= stoppedAt_ + kSettleTime);
}

} // namespace ronny::sim
