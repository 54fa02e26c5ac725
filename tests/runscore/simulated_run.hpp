// A test run of the simulated robot (the real firmware cores in a simulated
// maze) with chosen regulator gains, as a team does it at the track: power
// on in autonomous mode, send the gains, press start, let it drive. What
// the PC received comes back as timed events, as a recording holds them.
#ifndef RONNY_TESTS_RUNSCORE_SIMULATED_RUN_HPP
#define RONNY_TESTS_RUNSCORE_SIMULATED_RUN_HPP

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recording/timed_event.hpp"

namespace ronny::test {

struct SimulatedRunOptions {
    std::string maze;                  // a file of resources/mazes
    std::optional<uint8_t> kpByte;     // sent before the start; the firmware's default otherwise
    std::optional<uint8_t> kdByte;
    double seconds = 30;               // driven after the start (less when the mission ends)
    uint64_t seed = 1;
};

// The truth of a run, from the simulator's true pose every 10 ms while the
// robot drives along a grid line (its heading within 4 degrees of one): how
// far it was from the line through the squares' centres.
struct TrueLineKeeping {
    double rmsOffsetMm = 0;
    int sideChanges = 0; // crossings of the centre line
    double drivenMm = 0; // along grid lines
    double crossingsPerMetre() const { return drivenMm > 0 ? sideChanges / (drivenMm / 1000) : 0; }
};

struct SimulatedRun {
    std::vector<recording::TimedEvent> events; // what the PC received
    TrueLineKeeping truth;
};

SimulatedRun simulatedRun(const SimulatedRunOptions &options);

} // namespace ronny::test

#endif
