// What Gamepads does with or without SDL: choosing, and telling its users.
#include "gamepad/gamepads.hpp"

#include <algorithm>

namespace ronny::gamepad {

void Gamepads::choose(int id)
{
    const bool known =
        std::any_of(connected_.begin(), connected_.end(), [id](const GamepadInfo &info) { return info.id == id; });
    if (known && chosen_ != id) {
        setReading({}); // the new one starts with nothing held; the next poll reads it
        setChosen(id);
    }
}

void Gamepads::setChosen(std::optional<int> id)
{
    if (chosen_ != id) {
        chosen_ = id;
        emit chosenChanged(id);
    }
}

void Gamepads::setReading(const GamepadReading &reading)
{
    if (reading != reading_) {
        reading_ = reading;
        emit readingChanged(reading);
    }
}

} // namespace ronny::gamepad
