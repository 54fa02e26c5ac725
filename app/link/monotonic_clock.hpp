// One monotonic clock for timestamps that cross threads (latency figures,
// recordings): nanoseconds of std::chrono::steady_clock.
#ifndef RONNY_LINK_MONOTONIC_CLOCK_HPP
#define RONNY_LINK_MONOTONIC_CLOCK_HPP

#include <chrono>
#include <cstdint>

namespace ronny::link {

inline int64_t monotonicNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace ronny::link

#endif
