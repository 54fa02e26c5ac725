// What a 2015 robot would have sent the PC for the same mission as a
// standard-dialect stream (docs/reference/2015-system.md sections 2.3 and
// 2.4): the map, position and mode messages as they are; the sensor values
// under 0x40; odometry as one distance byte each time 100 mm are summed; and
// nothing of what this system added (regulator settings, mission phase, bus
// health) nor the tape mark, which the 2015 communication unit did not pass
// on. The result went through the 2015 dialect's encoder and decoder.
#ifndef RONNY_TESTS_MISSION_ROBOT_2015_STREAM_HPP
#define RONNY_TESTS_MISSION_ROBOT_2015_STREAM_HPP

#include <vector>

#include "recording/timed_event.hpp"

namespace ronny::mission::test {

std::vector<recording::TimedEvent> as2015Robot(const std::vector<recording::TimedEvent> &standard);

// The same stream without the mission phase (a standard robot whose
// firmware does not report it).
std::vector<recording::TimedEvent> withoutPhaseReports(const std::vector<recording::TimedEvent> &standard);

} // namespace ronny::mission::test

#endif
