// The course of one headless mission, whatever runs the robot (the
// simulator, firmware/sim/mission_run.hpp, or the emulated chips,
// firmware/emu): power on, press start after a second, and stop once the
// robot finished and came to rest, or the time limit passed.
#ifndef RONNY_SIM_MISSION_TIMELINE_HPP
#define RONNY_SIM_MISSION_TIMELINE_HPP

#include "sim/mission_report.hpp"
#include "sim/sim_time.hpp"

namespace ronny::sim {

// When the start button is pressed after power-on.
constexpr SimTime kMissionStartDelay = 1 * kSecond;
// Slices of simulated time between looks at the mission's progress.
constexpr SimTime kMissionSlice = 10 * kMillisecond;

class MissionTimeline {
public:
    // True once, at the first look at or after kMissionStartDelay.
    bool pressStartNow(SimTime now);
    // finished: the judge saw the mission end, or the robot says it stopped.
    bool over(SimTime now, bool finished);
    static constexpr SimTime limit() { return kMissionStartDelay + static_cast<SimTime>(kMissionTimeLimitS) * kSecond; }

private:
    bool started_ = false;
    SimTime stoppedAt_ = kNever;
};

} // namespace ronny::sim

#endif
