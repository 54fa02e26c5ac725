// What one bring-up step concluded: passed or not, why (a sentence for the
// person, with the figures it is based on), and the calibration fields it
// sets. A failed step sets nothing.
#ifndef RONNY_BRINGUP_STEP_OUTCOME_HPP
#define RONNY_BRINGUP_STEP_OUTCOME_HPP

#include <string>
#include <vector>

#include "bringup/calibration_set.hpp"

namespace ronny::bringup {

struct FieldValue {
    FieldRef ref;
    int value = 0;
};

struct StepOutcome {
    bool passed = false;
    std::string reason;
    std::vector<FieldValue> fields;

    static StepOutcome fail(std::string why) { return {false, std::move(why), {}}; }
    static StepOutcome pass(std::string why, std::vector<FieldValue> fields = {})
    {
        return {true, std::move(why), std::move(fields)};
    }
    // Puts the fields into `set`.
    void applyTo(CalibrationSet &set) const
    {
        for (const FieldValue &field : fields)
            set.set(field.ref.unit, field.ref.field, field.value);
    }
};

// A step's one computed field: passed with it when the firmware accepts the
// value, failed otherwise ("FIGURES is outside LOW .. HIGH: ADVICE").
StepOutcome fieldOutcome(FieldRef field, int value, const std::string &figures, const std::string &adviceIfOutside);

} // namespace ronny::bringup

#endif
