#include "tests/runscore/simulated_run.hpp"

#include <cmath>
#include <stdexcept>

#include "protocol/ronny_message.hpp"
#include "sim/maze_load.hpp"
#include "sim/robot_geometry.hpp"
#include "sim/simulation.hpp"

namespace ronny::test {

namespace {
constexpr sim::SimTime kSlice = 10 * sim::kMillisecond;

void sendByteCommand(sim::Simulation &simulation, size_t (*pack)(uint8_t *, size_t, uint8_t), uint8_t value)
{
    uint8_t frame[RONNY_MAX_FRAME];
    const size_t length = pack(frame, sizeof frame, value);
    simulation.pcWrite(frame, length);
}

void collect(sim::Simulation &simulation, ronny::Decoder &decoder, std::vector<recording::TimedEvent> &out)
{
    const std::vector<uint8_t> bytes = simulation.pcRead();
    std::vector<ronny::Event> events;
    decoder.feed(bytes.data(), bytes.size(), events);
    for (ronny::Event &event : events) {
        recording::TimedEvent timed;
        timed.direction = recording::Direction::Received;
        timed.timeUs = static_cast<uint64_t>(simulation.now() / sim::kMicrosecond);
        timed.event = std::move(event);
        out.push_back(std::move(timed));
    }
}
// Follows the true pose: the offset from the grid line the robot drives along.
class LineKeepingWatch {
public:
    void observe(const sim::Pose &pose)
    {
        const double quarter = sim::kPi / 2;
        const double nearest = std::round(pose.heading / quarter);
        const bool alongLine = std::abs(pose.heading - nearest * quarter) < 4.0 * sim::kPi / 180;
        if (alongLine && previous_) {
            const bool eastWest = static_cast<long>(nearest) % 2 == 0;
            const double across = eastWest ? pose.position.y : pose.position.x;
            const double offset = across - (std::floor(across / sim::kSquareMm) + 0.5) * sim::kSquareMm;
            sumOfSquares_ += offset * offset;
            ++samples_;
            const int sign = (offset > 0) - (offset < 0);
            if (sign != 0 && lastSign_ != 0 && sign != lastSign_) {
                ++truth_.sideChanges;
            }
            lastSign_ = sign != 0 ? sign : lastSign_;
            truth_.drivenMm += std::hypot(pose.position.x - previous_->position.x, pose.position.y - previous_->position.y);
        } else {
            lastSign_ = 0;
        }
        previous_ = pose;
    }
    TrueLineKeeping truth() const
    {
        TrueLineKeeping out = truth_;
        out.rmsOffsetMm = samples_ > 0 ? std::sqrt(sumOfSquares_ / samples_) : 0;
        return out;
    }

private:
    std::optional<sim::Pose> previous_;
    TrueLineKeeping truth_;
    double sumOfSquares_ = 0;
    long samples_ = 0;
    int lastSign_ = 0;
};
} // namespace

SimulatedRun simulatedRun(const SimulatedRunOptions &options)
{
    std::vector<std::string> problems;
    const auto maze = sim::loadValidMaze(options.maze, problems);
    if (!maze) {
        throw std::runtime_error("cannot load " + options.maze);
    }
    sim::SimulationOptions simulationOptions;
    simulationOptions.seed = options.seed;
    sim::Simulation simulation(*maze, simulationOptions);
    ronny::Decoder decoder;
    SimulatedRun run;
    LineKeepingWatch watch;
    const auto runFor = [&](sim::SimTime duration, bool started) {
        const sim::SimTime until = simulation.now() + duration;
        while (simulation.now() < until && !(started && simulation.missionStopped())) {
            simulation.runUntil(simulation.now() + kSlice);
            collect(simulation, decoder, run.events);
            if (started) {
                watch.observe(simulation.world().pose());
            }
        }
    };
    runFor(500 * sim::kMillisecond, false); // powered on
    if (options.kpByte) {
        sendByteCommand(simulation, ronny_pack_set_kp, *options.kpByte);
    }
    if (options.kdByte) {
        sendByteCommand(simulation, ronny_pack_set_kd, *options.kdByte);
    }
    runFor(500 * sim::kMillisecond, false);
    simulation.pressStart();
    runFor(static_cast<sim::SimTime>(options.seconds * static_cast<double>(sim::kSecond)), true);
    run.truth = watch.truth();
    return run;
}

} // namespace ronny::test
