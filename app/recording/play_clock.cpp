#include "recording/play_clock.hpp"

#include <algorithm>

namespace ronny::recording {

uint64_t PlayClock::timeOf(uint64_t recordedUs, bool &shortened)
{
    shortened = false;
    if (recordedUs > recorded_) { // the first record counts from the session start
        const uint64_t gap = recordedUs - recorded_;
        shortened = gap > kMaxGapUs;
        played_ += std::min(gap, kMaxGapUs);
    }
    recorded_ = std::max(recorded_, recordedUs);
    return played_;
}

} // namespace ronny::recording
