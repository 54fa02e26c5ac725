// Simulated time: integer nanoseconds since power-on, so event order is
// exact and a run is the same on every machine.
#ifndef RONNY_SIM_SIM_TIME_HPP
#define RONNY_SIM_SIM_TIME_HPP

#include <cstdint>
#include <limits>

namespace ronny::sim {

using SimTime = int64_t; // nanoseconds

constexpr SimTime kNever = std::numeric_limits<SimTime>::max();
constexpr SimTime kMicrosecond = 1000;
constexpr SimTime kMillisecond = 1000 * kMicrosecond;
constexpr SimTime kSecond = 1000 * kMillisecond;

// The firmware's clock: milliseconds, wrapping like a 32-bit counter.
inline uint32_t firmwareMs(SimTime t) { return static_cast<uint32_t>(t / kMillisecond); }

inline double seconds(SimTime t) { return static_cast<double>(t) / kSecond; }

} // namespace ronny::sim

#endif
