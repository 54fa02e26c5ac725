// Help > Keyboard shortcuts: the drive keys, the Stop keys and how driving
// is armed, from the teleop controller's own list, the menus' shortcuts,
// and the window's other controls (the gamepad's buttons) it is given.
#ifndef RONNY_WIDGETS_KEYBOARD_HELP_DIALOG_HPP
#define RONNY_WIDGETS_KEYBOARD_HELP_DIALOG_HPP

#include <QDialog>
#include <QTableWidget>

#include "widgets/teleop_controller.hpp"

namespace ronny::widgets {

class KeyboardHelpDialog : public QDialog {
    Q_OBJECT
public:
    explicit KeyboardHelpDialog(const QList<TeleopController::KeyBinding> &otherControls = {},
                                QWidget *parent = nullptr);

    QTableWidget *table() const { return table_; }

private:
    QTableWidget *table_;
};

} // namespace ronny::widgets

#endif
