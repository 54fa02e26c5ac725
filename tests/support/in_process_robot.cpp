#include "tests/support/in_process_robot.hpp"

#include <stdexcept>

#include "tests/support/process_runner.hpp"
#include "sim/maze_file.hpp"

namespace ronny::pose::test {

namespace {
constexpr sim::SimTime kSlice = 2 * sim::kMillisecond;

sim::SimulationOptions optionsFor(sim::RobotMode mode, uint64_t seed)
{
    sim::SimulationOptions options;
    options.mode = mode;
    options.seed = seed;
    return options;
}
} // namespace

InProcessRobot::InProcessRobot(const sim::Maze &maze, sim::RobotMode mode, const std::string &truthPath, uint64_t seed)
    : truthPath_(truthPath), simulation_(maze, optionsFor(mode, seed)), frame_(maze),
      trace_(std::make_unique<sim::TruthTrace>(truthPath, maze))
{
    trace_->sample(simulation_.now(), simulation_.world(), pcBytes_);
}

double InProcessRobot::nowS() { return sim::seconds(simulation_.now()); }

void InProcessRobot::send(uint8_t header) { simulation_.pcWrite(&header, 1); }

void InProcessRobot::pass(double seconds)
{
    const sim::SimTime until = simulation_.now() + static_cast<sim::SimTime>(seconds * sim::kSecond);
    do {
        simulation_.runUntil(std::min(until, simulation_.now() + kSlice));
        std::vector<uint8_t> bytes = simulation_.pcRead();
        if (!bytes.empty()) {
            pcBytes_ += bytes.size();
            chunks_.push_back({nowS(), std::move(bytes)});
        }
        trace_->sample(simulation_.now(), simulation_.world(), pcBytes_);
    } while (simulation_.now() < until);
}

sim::MapPose InProcessRobot::truth() { return frame_.toMapPose(simulation_.world().pose()); }

std::vector<TruthSample> InProcessRobot::truthSamples()
{
    trace_.reset(); // flushed and closed
    return parseTruthCsv(ronny::test::readFile(truthPath_));
}

MissionTruth runMissionInProcess(const sim::Maze &maze, const std::string &truthPath, uint64_t seed, double limitS)
{
    InProcessRobot robot(maze, sim::RobotMode::Autonomous, truthPath, seed);
    robot.pass(0.5);
    robot.simulation().pressStart();
    while (!robot.simulation().missionStopped() && robot.nowS() < limitS)
        robot.pass(0.1);
    robot.pass(1.0); // the last messages out
    MissionTruth mission;
    mission.stopped = robot.simulation().missionStopped();
    mission.collisions = robot.simulation().world().collisions();
    mission.chunks = robot.chunks();
    mission.truth = robot.truthSamples();
    return mission;
}

sim::Maze bundledMaze(const std::string &name)
{
    const sim::MazeReadResult read = sim::readMazeFile(std::string(RONNY_MAZE_DIR) + "/" + name);
    if (!read.maze)
        throw std::runtime_error("cannot read the maze " + name);
    return *read.maze;
}

} // namespace ronny::pose::test
