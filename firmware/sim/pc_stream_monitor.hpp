// Reads the bytes the robot sends to the PC with the protocol library's
// decoder, as the ground station would: counts messages and decoder errors
// and keeps what the robot reported about the maze.
#ifndef RONNY_SIM_PC_STREAM_MONITOR_HPP
#define RONNY_SIM_PC_STREAM_MONITOR_HPP

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "sim/robot_frame.hpp"
#include "sim/sim_time.hpp"

extern "C" {
#include "protocol/ronny_protocol.h"
}

namespace ronny::sim {

struct OdometryRelay {
    SimTime at;
    int distanceMm;
    int rotationDeg;
};

class PcStreamMonitor {
public:
    PcStreamMonitor();

    void feed(const uint8_t *bytes, size_t length, SimTime now);

    uint32_t messages() const { return decoder_.counters.messages; }
    uint32_t errors() const;
    uint64_t bytes() const { return decoder_.counters.bytes; }
    const std::set<MapCoordinate> &mappedSquares() const { return mappedSquares_; }
    const std::set<MapCoordinate> &mappedWalls() const { return mappedWalls_; }
    std::optional<MapCoordinate> goal() const { return goal_; }
    const std::vector<OdometryRelay> &odometry() const { return odometry_; }
    uint32_t countOf(ronny_msg_id id) const { return counts_[id]; }

private:
    static void onEvent(void *context, const ronny_event *event);
    void handle(const ronny_event &event);

    ronny_decoder decoder_;
    SimTime now_ = 0;
    std::set<MapCoordinate> mappedSquares_;
    std::set<MapCoordinate> mappedWalls_;
    std::optional<MapCoordinate> goal_;
    std::vector<OdometryRelay> odometry_;
    uint32_t counts_[RONNY_MSG_COUNT] = {};
};

} // namespace ronny::sim

#endif
