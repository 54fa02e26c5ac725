// One whole autonomous mission, headless and as fast as the host allows:
// power on, switch in autonomous, press start after a second, run until the
// robot is back across the start line after the delivery, the control unit
// stopped, or the time limit passed. Used by `ronny mission` and the tests.
#ifndef RONNY_SIM_MISSION_RUN_HPP
#define RONNY_SIM_MISSION_RUN_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/maze.hpp"
#include "sim/mission_report.hpp"
#include "sim/mission_timeline.hpp"
#include "sim/simulation.hpp"

namespace ronny::sim {

// Bytes that reached the PC together, and when (simulated time).
struct TimedChunk {
    SimTime at;
    std::vector<uint8_t> bytes;
};

struct MissionRun {
    MissionReport report;
    std::vector<uint8_t> pcStream; // every byte the PC received
    std::vector<TimedChunk> chunks; // the same bytes as read every 10 ms
    uint32_t decoderErrors = 0;    // of that stream
    SimTime simulated = 0;         // simulated time of the whole run
    std::string finalState;        // the control unit's mission state at the end
    SimulationCounters counters;
};

// watch, when given, is called after every slice of simulated time (10 ms);
// it may also send the PC's bytes (Simulation::pcWrite), as a station would.
MissionRun runMission(const Maze &maze, const SimulationOptions &options,
                      const std::function<void(Simulation &)> &watch = {});

} // namespace ronny::sim

#endif
