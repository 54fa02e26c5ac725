// The time between two readings (and two odometry sums) the station gets
// from the communication unit: its relay period, from the comm unit's own
// header.
#ifndef RONNY_TESTS_RUNSCORE_RELAY_PERIOD_HPP
#define RONNY_TESTS_RUNSCORE_RELAY_PERIOD_HPP

#include <cstdint>

#include "core/comm/relay.h"

namespace ronny::test {

inline constexpr uint64_t kRelayUs = uint64_t{RELAY_ODOMETRY_PERIOD_MS} * 1000;

} // namespace ronny::test

#endif
