// The session time a replay plays at: the recorded times, except that a time
// going backwards plays at once and a pause above kMaxGapUs is shortened to
// it, so no record time (a damaged one, 2^64-1 us, a clock that jumped) can
// stall a replay for ever. `ronny replay` and the station's replay use it.
#ifndef RONNY_RECORDING_PLAY_CLOCK_HPP
#define RONNY_RECORDING_PLAY_CLOCK_HPP

#include <cstdint>

namespace ronny::recording {

class PlayClock {
public:
    static constexpr uint64_t kMaxGapUs = 60ull * 1000 * 1000;

    // The playing time of the next record (records in file order);
    // `shortened` tells when its pause was cut to kMaxGapUs.
    uint64_t timeOf(uint64_t recordedUs, bool &shortened);

private:
    uint64_t recorded_ = 0; // the latest recorded time so far
    uint64_t played_ = 0;
};

} // namespace ronny::recording

#endif
