// Checking what the user typed into the tuning fields. A value either becomes
// exactly one wire byte or is refused with a message that says how to fix it.
#ifndef RONNY_WIDGETS_TUNING_INPUT_HPP
#define RONNY_WIDGETS_TUNING_INPUT_HPP

#include <QString>
#include <optional>

namespace ronny::widgets {

struct TuningInput {
    std::optional<int> wireValue; // the data byte (0..255) or signed trim; empty = refused
    QString message;              // what will be sent, or why it is refused
    bool accepted() const { return wireValue.has_value(); }
};

// KP or KD: a whole number, a multiple of 32, from 0 to 8160.
TuningInput parseGain(const QString &text);
// Motor trim: a whole number from -128 to 127 (negative: right motor faster).
TuningInput parseMotorTrim(const QString &text);

} // namespace ronny::widgets

#endif
