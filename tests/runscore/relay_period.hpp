// The time between two readings the station gets from the communication
// unit (it relays every fifth of the robot's 40 ms samples), from the robot's
// own headers. The tests send one odometry sum with each reading, as a
// recording where the comm unit summed the odometry between them would.
#ifndef RONNY_TESTS_RUNSCORE_RELAY_PERIOD_HPP
#define RONNY_TESTS_RUNSCORE_RELAY_PERIOD_HPP

#include <cstdint>

#include "core/comm/relay.h"
#include "core/control/control_regulator.h"

namespace ronny::test {

inline constexpr uint64_t kRelayUs = uint64_t{RELAY_SENSOR_EVERY} * CONTROL_REGULATOR_SAMPLE_MS * 1000;

} // namespace ronny::test

#endif
