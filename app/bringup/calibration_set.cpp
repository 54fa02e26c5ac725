#include "bringup/calibration_set.hpp"

#include <stdexcept>

#include "protocol/ronny_message.hpp"

extern "C" {
#include "core/control/control_calibration.h"
#include "core/sensor/sensor_calibration.h"
}

namespace ronny::bringup {

// The block's slots are the firmware's most fields per unit.
static_assert(CALIBRATION_MAX_FIELDS == 16u);

static const calibration_layout &layoutOf(CalUnit unit)
{
    return unit == CalUnit::Control ? control_calibration_layout : sensor_calibration_layout;
}

static void checkField(CalUnit unit, int field)
{
    if (field < 1 || field > fieldCount(unit))
        throw std::out_of_range(std::string(calUnitName(unit)) + " calibration has no field " + std::to_string(field));
}

const char *calUnitName(CalUnit unit)
{
    return unit == CalUnit::Control ? "control" : "sensor";
}

ronny_module moduleOf(CalUnit unit)
{
    return unit == CalUnit::Control ? RONNY_MODULE_CONTROL : RONNY_MODULE_SENSOR;
}

int fieldCount(CalUnit unit)
{
    return layoutOf(unit).count;
}

std::string fieldName(CalUnit unit, int field)
{
    return ronny::calibrationFieldName(moduleOf(unit), field);
}

FieldRange fieldRange(CalUnit unit, int field)
{
    checkField(unit, field);
    const calibration_range &range = layoutOf(unit).ranges[field - 1];
    return {range.low, range.high};
}

int fieldDefault(CalUnit unit, int field)
{
    checkField(unit, field);
    return layoutOf(unit).defaults[field - 1];
}

CalibrationSet CalibrationSet::defaults()
{
    CalibrationSet set;
    for (CalUnit unit : kCalUnits)
        for (int field = 1; field <= fieldCount(unit); ++field)
            set.set(unit, field, fieldDefault(unit, field));
    return set;
}

size_t CalibrationSet::slot(CalUnit unit, int field)
{
    checkField(unit, field);
    return static_cast<size_t>(unit) * kMaxFields + static_cast<size_t>(field - 1);
}

std::optional<int> CalibrationSet::value(CalUnit unit, int field) const
{
    return values_[slot(unit, field)];
}

int CalibrationSet::valueOrDefault(CalUnit unit, int field) const
{
    return value(unit, field).value_or(fieldDefault(unit, field));
}

void CalibrationSet::set(CalUnit unit, int field, int value)
{
    values_[slot(unit, field)] = value;
}

void CalibrationSet::clear(CalUnit unit, int field)
{
    values_[slot(unit, field)].reset();
}

bool CalibrationSet::complete() const
{
    for (CalUnit unit : kCalUnits)
        for (int field = 1; field <= fieldCount(unit); ++field)
            if (!value(unit, field))
                return false;
    return true;
}

bool CalibrationSet::empty() const
{
    for (const auto &value : values_)
        if (value)
            return false;
    return true;
}

} // namespace ronny::bringup
