// What the bring-up steps watch of the robot's telemetry: the odometry
// summed since a mark, the latest IR readings, the tape sensor's answers,
// the mode switch and the mission phase. The station feeds it every
// decoded message of the link (received and sent: a sent stop is the coast
// test's moment); each step reads the figures it needs and shows them live.
#ifndef RONNY_BRINGUP_TELEMETRY_TALLY_HPP
#define RONNY_BRINGUP_TELEMETRY_TALLY_HPP

#include <cstdint>
#include <optional>

#include "bringup/ir_identification.hpp"
#include "protocol/ronny_message.hpp"

namespace ronny::bringup {

class TelemetryTally {
public:
    // A message that arrived from the robot (`sent` false) or went to it.
    void onMessage(const ronny::Message &message, uint64_t timeUs, bool sent);

    // Starts the odometry sums again from zero.
    void markOdometry();
    int distanceMm() const { return distanceMm_; }
    int rotationUnits() const { return rotationUnits_; }
    int odometryRelays() const { return odometryRelays_; }

    std::optional<IrReadings> irReadings() const { return ir_; }
    // The latest tape_reference (0x70) reading, and how many have come.
    std::optional<int> tapeReference() const { return tapeReference_; }
    int tapeReferenceCount() const { return tapeReferences_; }
    int tapeFoundCount() const { return tapeFound_; }

    // The switch as the control unit last reported it (0x31, 0x32).
    std::optional<bool> autonomous() const { return autonomous_; }
    std::optional<int> missionPhase() const { return phase_; }
    uint64_t lastTimeUs() const { return lastTimeUs_; }

private:
    int distanceMm_ = 0;
    int rotationUnits_ = 0;
    int odometryRelays_ = 0;
    std::optional<IrReadings> ir_;
    std::optional<int> tapeReference_;
    int tapeReferences_ = 0;
    int tapeFound_ = 0;
    std::optional<bool> autonomous_;
    std::optional<int> phase_;
    uint64_t lastTimeUs_ = 0;
};

} // namespace ronny::bringup

#endif
