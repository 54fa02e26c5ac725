#include "station/gamepad_menu.hpp"

#include <QActionGroup>
#include <QMenu>

#include "gamepad/gamepad_buttons.hpp"

namespace ronny::station {

GamepadMenu::GamepadMenu(QMenu *menu, gamepad::Gamepads &gamepads)
    : QObject(menu), menu_(menu), gamepads_(gamepads), choices_(new QActionGroup(this))
{
    choices_->setExclusive(true);
    connect(&gamepads_, &gamepad::Gamepads::connectedChanged, this, &GamepadMenu::rebuild);
    connect(&gamepads_, &gamepad::Gamepads::chosenChanged, this, &GamepadMenu::rebuild);
    rebuild();
}

QAction *GamepadMenu::addNote(const QString &text)
{
    QAction *note = menu_->addAction(text);
    note->setEnabled(false);
    actions_ << note;
    return note;
}

void GamepadMenu::rebuild()
{
    for (QAction *action : std::as_const(actions_)) {
        menu_->removeAction(action);
        choices_->removeAction(action);
        action->deleteLater();
    }
    actions_.clear();
    actions_ << menu_->addSection(tr("Gamepad"));
    if (!gamepads_.unavailableReason().isEmpty()) {
        addNote(tr("No gamepads: %1").arg(gamepads_.unavailableReason()));
        return;
    }
    const QList<gamepad::GamepadInfo> connected = gamepads_.connected();
    if (connected.isEmpty()) {
        addNote(tr("No gamepad connected (plug one in to drive with it)"));
        return;
    }
    for (const gamepad::GamepadInfo &info : connected) {
        QAction *choice = menu_->addAction(info.name);
        choice->setCheckable(true);
        choice->setChecked(gamepads_.chosen() == info.id);
        choice->setActionGroup(choices_);
        const int id = info.id;
        connect(choice, &QAction::triggered, this, [this, id] { gamepads_.choose(id); });
        actions_ << choice;
    }
    addNote(tr("Hold %1 and push the left stick to drive; %2 stops")
                .arg(gamepad::deadManName(), gamepad::stopButtonName()));
}

QList<widgets::TeleopController::KeyBinding> gamepadHelpRows()
{
    return {{GamepadMenu::tr("Gamepad: hold %1").arg(gamepad::deadManName()),
             GamepadMenu::tr("the dead-man: the stick drives only while it is held; letting go stops")},
            {GamepadMenu::tr("Gamepad: the left stick"),
             GamepadMenu::tr("drive forward, backward, rotate left or right (with the dead-man held, after the "
                             "stick has been at rest)")},
            {GamepadMenu::tr("Gamepad: %1").arg(gamepad::stopButtonName()), GamepadMenu::tr("Stop")}};
}

} // namespace ronny::station
