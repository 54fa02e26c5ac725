#include "runscore/wall_error.hpp"

#include <algorithm>

namespace ronny::runscore {

WallError::WallError() { control_regulator_init(&regulator_); }

void WallError::restart()
{
    control_regulator_restart(&regulator_);
    previousUs_.reset();
}

WallErrorSample WallError::sample(uint64_t timeUs, const std::array<uint16_t, RONNY_IR_COUNT> &mm)
{
    if (previousUs_ && (timeUs < *previousUs_ || timeUs - *previousUs_ > kRestartGapUs)) {
        restart();
    }
    const uint64_t elapsedMs = previousUs_ ? std::max((timeUs - *previousUs_) / 1000, kRelayPeriodMs) : 0;
    control_regulator_sample_after(&regulator_, mm.data(),
                                   static_cast<uint16_t>(std::min<uint64_t>(elapsedMs, UINT16_MAX)));
    previousUs_ = timeUs;
    WallErrorSample out;
    out.timeUs = timeUs;
    out.errorMm = regulator_.error_mm;
    out.leftUsable = (regulator_.usable_sides & CONTROL_SIDE_LEFT) != 0;
    out.rightUsable = (regulator_.usable_sides & CONTROL_SIDE_RIGHT) != 0;
    return out;
}

} // namespace ronny::runscore
