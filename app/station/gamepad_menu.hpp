// The gamepad part of the Drive menu: the gamepads connected now by name,
// the chosen one checked (choosing another is a click), and which buttons
// drive and stop; or why there are none: none plugged in, or gamepads
// unavailable in this build or on this computer.
#ifndef RONNY_STATION_GAMEPAD_MENU_HPP
#define RONNY_STATION_GAMEPAD_MENU_HPP

#include <QList>
#include <QObject>

#include "gamepad/gamepads.hpp"
#include "widgets/teleop_controller.hpp"

class QAction;
class QActionGroup;
class QMenu;

namespace ronny::station {

class GamepadMenu : public QObject {
    Q_OBJECT
public:
    // Adds the part at the end of `menu`, kept up to date.
    GamepadMenu(QMenu *menu, gamepad::Gamepads &gamepads);

    QList<QAction *> actions() const { return actions_; }

private:
    void rebuild();
    QAction *addNote(const QString &text);

    QMenu *menu_;
    gamepad::Gamepads &gamepads_;
    QActionGroup *choices_;
    QList<QAction *> actions_;
};

// The gamepad's controls for Help > Keyboard shortcuts: the dead-man, the
// stick and the Stop button.
QList<widgets::TeleopController::KeyBinding> gamepadHelpRows();

} // namespace ronny::station

#endif
