#include "widgets/teleop_pad.hpp"

#include <QGridLayout>
#include <QVBoxLayout>

namespace ronny::widgets {

TeleopPad::TeleopPad(TeleopController &controller, QWidget *parent)
    : QWidget(parent), controller_(controller), status_(new QLabel(this))
{
    status_->setWordWrap(true);
    auto *grid = new QGridLayout;
    grid->addWidget(makeButton(link::DriveCommand::ForwardLeft, tr("Q\nforward left")), 0, 0);
    grid->addWidget(makeButton(link::DriveCommand::Forward, tr("W\nforward")), 0, 1);
    grid->addWidget(makeButton(link::DriveCommand::ForwardRight, tr("E\nforward right")), 0, 2);
    grid->addWidget(makeButton(link::DriveCommand::RotateLeft, tr("A\nrotate left")), 1, 0);
    grid->addWidget(makeButton(link::DriveCommand::Backward, tr("S\nbackward")), 1, 1);
    grid->addWidget(makeButton(link::DriveCommand::RotateRight, tr("D\nrotate right")), 1, 2);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addWidget(status_);

    connect(&controller_, &TeleopController::activeCommandChanged, this, &TeleopPad::refresh);
    connect(&controller_, &TeleopController::blockedReasonChanged, this, &TeleopPad::refresh);
    refresh();
}

QPushButton *TeleopPad::makeButton(link::DriveCommand command, const QString &text)
{
    auto *button = new QPushButton(text, this);
    // Clicking a button must not take the keyboard focus from the window,
    // or the keys would stop driving.
    button->setFocusPolicy(Qt::NoFocus);
    button->setMinimumSize(84, 48);
    connect(button, &QPushButton::pressed, this, [this, command] { controller_.press(command); });
    connect(button, &QPushButton::released, this, [this, command] { controller_.release(command); });
    buttons_.insert(command, button);
    return button;
}

void TeleopPad::refresh()
{
    const bool blocked = controller_.isBlocked();
    for (QPushButton *button : std::as_const(buttons_)) {
        button->setEnabled(!blocked);
    }
    if (blocked) {
        status_->setText(tr("Driving disabled: %1").arg(controller_.blockedReason()));
    } else if (const auto command = controller_.activeCommand()) {
        status_->setText(tr("Driving: %1 (20 commands a second while held).").arg(link::driveCommandName(*command)));
    } else {
        status_->setText(tr("Hold W A S D Q E, the arrow keys or a button to drive."));
    }
}

} // namespace ronny::widgets
