#include "teleop/gamepad_driver.hpp"

#include "teleop/stick_command.hpp"

namespace ronny::teleop {

GamepadDriver::Step GamepadDriver::read(const gamepad::GamepadReading &reading, bool armed)
{
    Step step;
    if (reading.stop && !stopHeld_) {
        step.stop = true;
        centred_ = false;
    }
    stopHeld_ = reading.stop;
    if (!reading.deadMan) {
        step.stop = step.stop || (deadMan_ && drove_);
        deadMan_ = false;
        drove_ = false;
        centred_ = false;
        driving_.reset();
        return step;
    }
    if (!deadMan_) {
        deadMan_ = true;
        centred_ = false;
    }
    const auto command = stickCommand(reading.stickX, reading.stickY);
    if (!armed) {
        centred_ = false;
    } else if (!command) {
        centred_ = true;
    }
    driving_ = centred_ ? command : std::nullopt;
    drove_ = drove_ || driving_.has_value();
    step.drive = driving_;
    return step;
}

GamepadDriver::Step GamepadDriver::unplugged()
{
    Step step;
    step.stop = deadMan_ && drove_;
    *this = GamepadDriver();
    return step;
}

GamepadDriver::State GamepadDriver::state() const
{
    if (!deadMan_) {
        return State::DeadManReleased;
    }
    if (!centred_) {
        return State::CentreFirst;
    }
    return driving_ ? State::Driving : State::Ready;
}

} // namespace ronny::teleop
