// The calibration of one robot as the station sees it: a value for each
// field of the control unit's and the sensor unit's calibration blocks
// (the lists of app/protocol/ronny_message_table.h), each one possibly not
// known (a file may hold only some; a read-back may not have come yet).
// The defaults and the accepted ranges are the firmware's own
// (firmware/core/control/control_calibration.c,
// firmware/core/sensor/sensor_calibration.c), so a value the station
// accepts is one the robot accepts.
#ifndef RONNY_BRINGUP_CALIBRATION_SET_HPP
#define RONNY_BRINGUP_CALIBRATION_SET_HPP

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "protocol/ronny_protocol.h"

namespace ronny::bringup {

// The two units that keep a calibration block.
enum class CalUnit { Control = 0, Sensor = 1 };
constexpr std::array<CalUnit, 2> kCalUnits = {CalUnit::Control, CalUnit::Sensor};

// "control", "sensor"
const char *calUnitName(CalUnit unit);
ronny_module moduleOf(CalUnit unit);
// Fields 1..fieldCount(unit) (0 is the block itself).
int fieldCount(CalUnit unit);
// "rotation_units_per_degree"
std::string fieldName(CalUnit unit, int field);

struct FieldRange {
    int low = 0;
    int high = 0;
    bool contains(int value) const { return value >= low && value <= high; }
};
FieldRange fieldRange(CalUnit unit, int field);
int fieldDefault(CalUnit unit, int field);

// One field of one unit.
struct FieldRef {
    CalUnit unit = CalUnit::Control;
    int field = 0;
    bool operator==(const FieldRef &other) const { return unit == other.unit && field == other.field; }
};

class CalibrationSet {
public:
    // Every field at the firmware's default.
    static CalibrationSet defaults();

    std::optional<int> value(CalUnit unit, int field) const;
    std::optional<int> value(FieldRef ref) const { return value(ref.unit, ref.field); }
    // The value, or the firmware's default when it is not known.
    int valueOrDefault(CalUnit unit, int field) const;
    void set(CalUnit unit, int field, int value);
    void clear(CalUnit unit, int field);
    bool complete() const;
    bool empty() const;

    bool operator==(const CalibrationSet &other) const { return values_ == other.values_; }
    bool operator!=(const CalibrationSet &other) const { return !(*this == other); }

private:
    static constexpr int kMaxFields = 16;
    static size_t slot(CalUnit unit, int field);
    std::array<std::optional<int>, 2 * kMaxFields> values_{};
};

} // namespace ronny::bringup

#endif
