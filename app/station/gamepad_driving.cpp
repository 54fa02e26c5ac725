#include "station/gamepad_driving.hpp"

#include "gamepad/gamepad_buttons.hpp"

namespace ronny::station {

namespace {
// The one input a gamepad is to the teleop rules, whichever is chosen.
const teleop::DriveInput kGamepadInput{teleop::DriveSource::Gamepad, 0};
} // namespace

GamepadDriving::GamepadDriving(widgets::TeleopController &teleop, QObject *parent)
    : QObject(parent), teleop_(teleop), gamepads_(this)
{
    connect(&gamepads_, &gamepad::Gamepads::readingChanged, this, &GamepadDriving::read);
    connect(&gamepads_, &gamepad::Gamepads::chosenUnplugged, this, &GamepadDriving::forget);
    connect(&gamepads_, &gamepad::Gamepads::chosenChanged, this, &GamepadDriving::forget);
    // Arming (the focus on the map or the pad) changes what the same
    // reading may do.
    connect(&teleop_, &widgets::TeleopController::armedChanged, this, &GamepadDriving::read);
    connect(&gamepads_, &gamepad::Gamepads::connectedChanged, this, &GamepadDriving::showStatus);
    connect(&teleop_, &widgets::TeleopController::activeCommandChanged, this, &GamepadDriving::showStatus);
    connect(&teleop_, &widgets::TeleopController::blockedReasonChanged, this, &GamepadDriving::showStatus);
}

// Not armed unless the robot reported manual mode: a gamepad driving when
// the mode goes away (autonomous, a new robot) stops at once, and drives
// again only after its stick was back at the centre.
void GamepadDriving::read()
{
    apply(driver_.read(gamepads_.reading(), teleop_.isArmed() && mode_ == model::RobotMode::Manual));
}

void GamepadDriving::setRobotMode(model::RobotMode mode)
{
    if (mode != mode_) {
        mode_ = mode;
        read();
    }
}

void GamepadDriving::forget() { apply(driver_.unplugged()); }

void GamepadDriving::apply(teleop::GamepadDriver::Step step)
{
    // Released before the stop, so the stop leaves nothing held.
    if (step.drive) {
        teleop_.pressInput(kGamepadInput, *step.drive);
    } else {
        teleop_.releaseInput(kGamepadInput);
    }
    if (step.stop) {
        teleop_.stop();
    }
    showStatus();
}

void GamepadDriving::showStatus()
{
    const QString status = statusText();
    if (status != status_) {
        status_ = status;
        emit statusChanged(status);
    }
}

QString GamepadDriving::statusText() const
{
    if (!gamepads_.chosen()) {
        return {};
    }
    using State = teleop::GamepadDriver::State;
    if (teleop_.isBlocked()) {
        return tr("Gamepad: driving disabled: %1").arg(teleop_.blockedReason());
    }
    if (mode_ != model::RobotMode::Manual) {
        return tr("Gamepad: drives once the robot reports manual mode.");
    }
    if (!teleop_.isArmed()) {
        return tr("Gamepad: click the map or the pad to drive; then hold %1.").arg(gamepad::deadManName());
    }
    switch (driver_.state()) {
    case State::DeadManReleased:
        return tr("Gamepad: hold %1 to drive with the left stick; %2 stops.")
            .arg(gamepad::deadManName(), gamepad::stopButtonName());
    case State::CentreFirst:
        return tr("Gamepad: let the left stick back to the centre, then push it.");
    case State::Ready:
        return tr("Gamepad ready: push the left stick; let go of %1 to stop.").arg(gamepad::deadManName());
    case State::Driving:
        if (teleop_.activeSource() != teleop::DriveSource::Gamepad) {
            // A Stop, or the keys or the pad acted last.
            return tr("Gamepad ignored: centre the stick, then push it again.");
        }
        return tr("Gamepad driving: %1.").arg(session::driveCommandName(*teleop_.activeCommand()));
    }
    return {};
}

} // namespace ronny::station
