// One whole autonomous mission on the emulated chips, scored by the same
// judge as `ronny mission` (firmware/sim's MissionObserver) on the same
// timeline (MissionTimeline). It also ends when a chip crashes, or when
// the robot has not moved for kStandstillLimit after the start (the
// firmware gave up or hangs: the score is then the overtime score).
#ifndef RONNY_EMU_EMULATED_MISSION_HPP
#define RONNY_EMU_EMULATED_MISSION_HPP

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "emu/emulated_robot.hpp"
#include "sim/mission_timeline.hpp"

namespace ronny::emu {

constexpr SimTime kStandstillLimit = 30 * sim::kSecond;

struct EmulatedMissionRun {
    sim::MissionReport report;
    SimTime emulated = 0;
    double wallSeconds = 0.0;
    double cpuSeconds = 0.0;
    std::optional<Crash> crash;
    bool stoodStill = false;
    std::array<StackUsage, kUnitCount> stack{};
    std::array<std::vector<std::string>, kUnitCount> warnings;
    uint32_t decoderErrors = 0;
    uint64_t bytesToPc = 0;
    uint32_t busTransfers = 0;
    uint32_t busIncomplete = 0; // transfers with a byte not acknowledged
    std::array<TwiCounters, kUnitCount> twi{};
};

EmulatedMissionRun runEmulatedMission(const sim::Maze &maze, const EmulatorImages &images,
                                      const EmulatorOptions &options,
                                      const std::function<void(EmulatedRobot &)> &watch = {});

} // namespace ronny::emu

#endif
