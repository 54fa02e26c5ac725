#include "emu/emulated_mission.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::emu {

namespace {
double travelled(const EmulatedRobot &robot)
{
    const sim::DriveTrain &drive = robot.world().driveTrain();
    return std::abs(drive.travelledMm(sim::Wheel::Left)) + std::abs(drive.travelledMm(sim::Wheel::Right));
}
} // namespace

EmulatedMissionRun runEmulatedMission(const sim::Maze &maze, const EmulatorImages &images,
                                      const EmulatorOptions &options, const std::function<void(EmulatedRobot &)> &watch)
{
    EmulatorOptions autonomous = options;
    autonomous.mode = SwitchPosition::Autonomous;
    EmulatedRobot robot(maze, images, autonomous);
    EmulatedMissionRun run;
    sim::MissionTimeline timeline;
    double lastTravel = 0.0;
    SimTime lastMove = 0;
    for (;;) {
        robot.runUntil(robot.now() + sim::kMissionSlice);
        if (timeline.pressStartNow(robot.now())) {
            robot.pressStart();
            lastMove = robot.now();
        }
        if (watch)
            watch(robot);
        robot.pcRead(); // what the watcher left: to the judge's stream only
        if (robot.crash())
            break;
        const double travel = travelled(robot);
        if (travel > lastTravel + 5.0) {
            lastTravel = travel;
            lastMove = robot.now();
        }
        const bool started = robot.mission().startedAt().has_value();
        if (started && robot.mission().phase() != sim::MissionPhase::Finished &&
            robot.now() - lastMove > kStandstillLimit) {
            run.stoodStill = true;
            break;
        }
        if (timeline.over(robot.now(), robot.mission().phase() == sim::MissionPhase::Finished))
            break;
    }
    run.report = robot.missionReport();
    run.emulated = robot.now();
    run.wallSeconds = robot.wallSecondsTotal();
    run.cpuSeconds = robot.cpuSecondsTotal();
    run.crash = robot.crash();
    run.decoderErrors = robot.pcStream().errors();
    run.bytesToPc = robot.serialLine().bytesReceived();
    for (Unit unit : kUnits) {
        const size_t i = static_cast<size_t>(unit);
        run.stack[i] = robot.chip(unit).stackUsage();
        run.warnings[i] = robot.chip(unit).warnings();
        run.twi[i] = robot.peripherals(unit).twi.controller().counters();
    }
    run.busTransfers = static_cast<uint32_t>(robot.busMonitor().transfersTotal());
    run.busIncomplete = static_cast<uint32_t>(robot.busMonitor().incompleteTotal());
    return run;
}

} // namespace ronny::emu
