#include "mission_run.hpp"

namespace ronny::sim {

namespace {
// Slices of simulated time between looks at the mission's progress.
constexpr SimTime kSlice = 10 * kMillisecond;
// After the control unit says it is finished, let the robot come to rest.
constexpr SimTime kSettleTime = 2 * kSecond;
} // namespace

MissionRun runMission(const Maze &maze, const SimulationOptions &options,
                      const std::function<void(const Simulation &)> &watch)
{
    SimulationOptions autonomous = options;
    autonomous.mode = RobotMode::Autonomous;
    Simulation sim(maze, autonomous);
    MissionRun run;
    const SimTime limit = kMissionStartDelay + static_cast<SimTime>(kMissionTimeLimitS) * kSecond;
    SimTime stoppedAt = kNever;
    bool started = false;
    while (sim.now() < limit) {
        sim.step(kSlice);
        if (!started && sim.now() >= kMissionStartDelay) {
            sim.pressStart();
            started = true;
        }
        if (watch)
            watch(sim);
        std::vector<uint8_t> bytes = sim.pcRead();
        if (!bytes.empty()) {
            run.pcStream.insert(run.pcStream.end(), bytes.begin(), bytes.end());
            run.chunks.push_back({sim.now(), std::move(bytes)});
        }
        const bool finished = sim.mission().phase() == MissionPhase::Finished || sim.missionStopped();
        if (finished && stoppedAt == kNever)
            stoppedAt = sim.now();
        if (stoppedAt != kNever && sim.now() >= stoppedAt + kSettleTime)
            break;
    }
    run.report = sim.missionReport();
    run.decoderErrors = sim.pcStream().errors();
    run.simulated = sim.now();
    run.finalState = sim.missionStateName();
    run.counters = sim.counters();
    return run;
}

} // namespace ronny::sim
