#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

StepOutcome fieldOutcome(FieldRef field, int value, const std::string &figures, const std::string &adviceIfOutside)
{
    const FieldRange range = fieldRange(field.unit, field.field);
    if (!range.contains(value))
        return StepOutcome::fail(figures + " is outside " + std::to_string(range.low) + " .. " +
                                 std::to_string(range.high) + ": " + adviceIfOutside);
    return StepOutcome::pass(figures, {{field, value}});
}

} // namespace ronny::bringup
