// The simulated robot in this process, stepped as fast as it computes: what
// the PC receives (chunks every 2 ms of simulated time) and the true pose
// (the simulator's truth trace, sim/truth_trace.hpp, the same file `ronny
// sim --truth` writes) for the truth tests of every bundled maze.
#ifndef RONNY_TESTS_SUPPORT_IN_PROCESS_ROBOT_HPP
#define RONNY_TESTS_SUPPORT_IN_PROCESS_ROBOT_HPP

#include <memory>
#include <string>
#include <vector>

#include "tests/support/manual_route.hpp"
#include "tests/support/pose_truth.hpp"
#include "sim/simulation.hpp"
#include "sim/truth_trace.hpp"

namespace ronny::pose::test {

class InProcessRobot : public RouteRobot {
public:
    // `truthPath`: where the truth trace goes (a file of the test's own).
    InProcessRobot(const sim::Maze &maze, sim::RobotMode mode, const std::string &truthPath, uint64_t seed = 1);

    double nowS() override;
    void send(uint8_t header) override;
    void pass(double seconds) override;
    sim::MapPose truth() override;

    sim::Simulation &simulation() { return simulation_; }
    const std::vector<Chunk> &chunks() const { return chunks_; }
    // The truth written so far, read back from the trace.
    std::vector<TruthSample> truthSamples();

private:
    std::string truthPath_;
    sim::Simulation simulation_;
    sim::RobotFrame frame_;
    std::unique_ptr<sim::TruthTrace> trace_;
    std::vector<Chunk> chunks_;
    uint64_t pcBytes_ = 0;
};

// A whole autonomous mission in `maze` (start pressed after half a second),
// to its end or `limitS` of simulated time.
struct MissionTruth {
    std::vector<Chunk> chunks;
    std::vector<TruthSample> truth;
    bool stopped = false;
    int collisions = 0;
};
MissionTruth runMissionInProcess(const sim::Maze &maze, const std::string &truthPath, uint64_t seed = 1,
                                 double limitS = 200.0);

// A bundled maze, read from resources/mazes.
sim::Maze bundledMaze(const std::string &name);

} // namespace ronny::pose::test

#endif
