// When the start button was pressed in a session: the control unit reports
// autonomous mode (0x31) and its regulator settings as the button starts a
// mission (firmware/core/control: control_start_button), and the robot
// drives off. The start is the last autonomous-mode report before the
// robot's first movement after one; runs set side by side are aligned there.
#ifndef RONNY_RUNSCORE_RUN_START_HPP
#define RONNY_RUNSCORE_RUN_START_HPP

#include <cstdint>
#include <optional>

#include "recording/timed_event.hpp"

namespace ronny::runscore {

class RunStart {
public:
    void apply(const recording::TimedEvent &event);
    // Known once the robot moved after an autonomous-mode report.
    std::optional<uint64_t> startUs() const { return startUs_; }

private:
    std::optional<uint64_t> lastAutonomousUs_;
    std::optional<uint64_t> startUs_;
};

} // namespace ronny::runscore

#endif
