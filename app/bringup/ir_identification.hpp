// Which IR sensor is which: the person covers each sensor in turn (a hand
// about 10 cm in front of it) and the station sees which reading changed.
// Only the right pair's order is a calibration field (right_front_on_adc3,
// docs/bring-up.md fact 2); any other mix-up is the harness's fault.
#ifndef RONNY_BRINGUP_IR_IDENTIFICATION_HPP
#define RONNY_BRINGUP_IR_IDENTIFICATION_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

// The five readings of one sensor_relay, in 0x40 order (mm; 65535 nothing
// in range, 0 closer than the range).
using IrReadings = std::array<uint16_t, RONNY_IR_COUNT>;

// A hand counts when it moves a reading by this much.
constexpr int kCoverChangeMm = 40;

// "left_rear", ... (the 0x40 field names).
std::string irSensorName(ronny_ir_sensor sensor);

// The sensor whose reading changed from `before` to `now`: the one that
// changed most, at least kCoverChangeMm and twice as much as any other;
// nothing (and *why) when no reading or more than one moved.
std::optional<ronny_ir_sensor> changedSensor(const IrReadings &before, const IrReadings &now, std::string *why);

class IrIdentification {
public:
    // Covering `covered` moved the reading of `seen`.
    void record(ronny_ir_sensor covered, ronny_ir_sensor seen);
    bool recorded(ronny_ir_sensor covered) const { return seen_[covered].has_value(); }
    // All five covered: passes with right_front_on_adc3 (the current value
    // kept or flipped) when each sensor moved its own reading or the right
    // pair moved each other's.
    StepOutcome outcome(int currentRightFrontOnAdc3) const;

private:
    std::array<std::optional<ronny_ir_sensor>, RONNY_IR_COUNT> seen_{};
};

} // namespace ronny::bringup

#endif
