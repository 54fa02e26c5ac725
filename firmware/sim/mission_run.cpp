#include "sim/mission_run.hpp"

namespace ronny::sim {

MissionRun runMission(const Maze &maze, const SimulationOptions &options,
                      const std::function<void(Simulation &)> &watch)
{
    SimulationOptions autonomous = options;
    autonomous.mode = RobotMode::Autonomous;
    Simulation sim(maze, autonomous);
    MissionRun run;
    MissionTimeline timeline;
    for (;;) {
        sim.step(kMissionSlice);
        if (timeline.pressStartNow(sim.now()))
            sim.pressStart();
        if (watch)
            watch(sim);
        std::vector<uint8_t> bytes = sim.pcRead();
        if (!bytes.empty()) {
            run.pcStream.insert(run.pcStream.end(), bytes.begin(), bytes.end());
            run.chunks.push_back({sim.now(), std::move(bytes)});
        }
        const bool finished = sim.mission().phase() == MissionPhase::Finished || sim.missionStopped();
        if (timeline.over(sim.now(), finished))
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
