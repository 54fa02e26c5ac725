// The simulated robot's true pose written down as it moves, for measuring
// the ground station's estimate against it (`ronny sim --truth FILE`,
// `ronny-emu serve --truth FILE`; docs/pose-estimation.md). CSV, one line
// every kInterval of simulated time:
//
//   sim_s,pc_bytes,x_mm,y_mm,heading_deg,collisions
//
// pc_bytes is how many bytes of the robot's stream the PC had been given by
// then, so a reader can tell what the PC knew of this moment however late the
// bytes arrived; the pose is in the robot's map frame (MapPose).
#ifndef RONNY_SIM_TRUTH_TRACE_HPP
#define RONNY_SIM_TRUTH_TRACE_HPP

#include <cstdint>
#include <cstdio>
#include <string>

#include "sim/maze.hpp"
#include "sim/robot_frame.hpp"
#include "sim/sim_time.hpp"
#include "sim/world.hpp"

namespace ronny::sim {

class TruthTrace {
public:
    static constexpr SimTime kInterval = 10 * kMillisecond;

    // Creates (or replaces) the file; std::runtime_error naming it when that
    // fails.
    TruthTrace(const std::string &path, const Maze &maze);
    ~TruthTrace();
    TruthTrace(const TruthTrace &) = delete;
    TruthTrace &operator=(const TruthTrace &) = delete;

    // Writes a line when kInterval has passed since the last one.
    void sample(SimTime now, const World &world, uint64_t pcBytes);
    // Empty while every write succeeded; else why the file is incomplete.
    const std::string &error() const { return error_; }

private:
    std::FILE *file_;
    std::string path_;
    RobotFrame frame_;
    SimTime next_ = 0;
    std::string error_;
};

} // namespace ronny::sim

#endif
