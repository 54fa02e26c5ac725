// Watches the simulated world during an autonomous mission and scores it as
// a competition judge would (2015 system section 10.2): when the start line is
// crossed, which squares the rescue drive passes, where the package lies.
#ifndef RONNY_SIM_MISSION_OBSERVER_HPP
#define RONNY_SIM_MISSION_OBSERVER_HPP

#include <optional>
#include <vector>

#include "sim/maze.hpp"
#include "sim/mission_report.hpp"
#include "sim/pc_stream_monitor.hpp"
#include "sim/robot_frame.hpp"
#include "sim/sim_time.hpp"
#include "sim/world.hpp"

namespace ronny::sim {

enum class MissionPhase { WaitingForStart, Mapping, Rescue, Finished };

class MissionObserver {
public:
    explicit MissionObserver(const Maze &maze);

    void startPressed(SimTime now);
    // Call after every physics step.
    void update(SimTime now, const World &world);

    MissionPhase phase() const { return phase_; }
    // True once the time limit has passed since the start button.
    bool overTime(SimTime now) const;
    std::optional<SimTime> startedAt() const { return startedAt_; }

    MissionReport report(const World &world, const PcStreamMonitor &stream) const;

private:
    // How far the robot's centre is past the start line into the start area (mm).
    double depthIntoStartArea(Point centre) const;
    void trackRescueLeg(Square square);

    Maze maze_;
    Square start_, entrance_, goal_;
    RobotFrame frame_;
    MissionPhase phase_ = MissionPhase::WaitingForStart;
    std::optional<SimTime> startedAt_, mappingEndedAt_, rescueEndedAt_;
    bool goalReached_ = false;
    int dropsSeen_ = 0;
    std::vector<Square> leg_;        // squares since the robot last stood in the start area
    std::vector<Square> rescuePath_; // the leg that ended with the package drop
};

} // namespace ronny::sim

#endif
