// The on-screen driving buttons (act like the keys while pressed) and a line
// that says what teleop is doing or why it is disabled.
#ifndef RONNY_WIDGETS_TELEOP_PAD_HPP
#define RONNY_WIDGETS_TELEOP_PAD_HPP

#include <QLabel>
#include <QMap>
#include <QPushButton>
#include <QWidget>

#include "widgets/teleop_controller.hpp"

namespace ronny::widgets {

class TeleopPad : public QWidget {
    Q_OBJECT
public:
    explicit TeleopPad(TeleopController &controller, QWidget *parent = nullptr);

    QPushButton *button(link::DriveCommand command) const { return buttons_.value(command); }
    QString statusText() const { return status_->text(); }

private:
    QPushButton *makeButton(link::DriveCommand command, const QString &text);
    void refresh();

    TeleopController &controller_;
    QMap<link::DriveCommand, QPushButton *> buttons_;
    QLabel *status_;
};

} // namespace ronny::widgets

#endif
