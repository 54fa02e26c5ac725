// The window's gamepad: the chosen gamepad's readings (app/gamepad) through
// the dead-man rule (teleop::GamepadDriver) into the window's manual
// driving (widgets::TeleopController), as one more input beside the keys
// and the pad; and the line the window shows about it: which button is the
// dead-man and what the gamepad does now.
#ifndef RONNY_STATION_GAMEPAD_DRIVING_HPP
#define RONNY_STATION_GAMEPAD_DRIVING_HPP

#include <QObject>
#include <QString>

#include "gamepad/gamepads.hpp"
#include "model/robot_state.hpp"
#include "teleop/gamepad_driver.hpp"
#include "widgets/teleop_controller.hpp"

namespace ronny::station {

class GamepadDriving : public QObject {
    Q_OBJECT
public:
    explicit GamepadDriving(widgets::TeleopController &teleop, QObject *parent = nullptr);

    gamepad::Gamepads &gamepads() { return gamepads_; }
    teleop::GamepadDriver::State state() const { return driver_.state(); }
    // Empty while no gamepad is connected.
    QString statusText() const;
    // The mode the robot reports: the gamepad drives in manual mode only.
    void setRobotMode(model::RobotMode mode);

signals:
    void statusChanged(const QString &text);

private:
    void read();
    void forget();
    void apply(teleop::GamepadDriver::Step step);
    void showStatus();

    widgets::TeleopController &teleop_;
    gamepad::Gamepads gamepads_;
    teleop::GamepadDriver driver_;
    QString status_;
    model::RobotMode mode_ = model::RobotMode::Unknown;
};

} // namespace ronny::station

#endif
