#include "widgets/teleop_pad.hpp"

#include <QGridLayout>
#include <QPainter>
#include <QVBoxLayout>

#include "widgets/map_view.hpp"
#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

TeleopPad::TeleopPad(TeleopController &controller, QWidget *parent)
    : QFrame(parent), controller_(controller), stop_(new QPushButton(tr("STOP\nSpace / Esc"), this)),
      status_(new QLabel(this))
{
    setFocusPolicy(Qt::StrongFocus);
    setFrameShape(QFrame::StyledPanel);
    setLineWidth(2);
    setToolTip(tr("Click here or on the map (or Tab here) to drive with the keys."));
    status_->setWordWrap(true);
    auto *grid = new QGridLayout;
    grid->addWidget(makeButton(session::DriveCommand::ForwardLeft, tr("Q\nfwd left")), 0, 0);
    grid->addWidget(makeButton(session::DriveCommand::Forward, tr("W\nforward")), 0, 1);
    grid->addWidget(makeButton(session::DriveCommand::ForwardRight, tr("E\nfwd right")), 0, 2);
    grid->addWidget(makeButton(session::DriveCommand::RotateLeft, tr("A\nrotate left")), 1, 0);
    grid->addWidget(makeButton(session::DriveCommand::Backward, tr("S\nbackward")), 1, 1);
    grid->addWidget(makeButton(session::DriveCommand::RotateRight, tr("D\nrotate right")), 1, 2);
    // Stop is the biggest control: the whole width, twice a button's height.
    stop_->setFocusPolicy(Qt::NoFocus);
    stop_->setMinimumHeight(48);
    stop_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    QFont bold = stop_->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.25);
    stop_->setFont(bold);
    stop_->setToolTip(tr("Stop sending and send the robot a stop"));
    grid->addWidget(stop_, 2, 0, 1, 3);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addWidget(status_);
    layout->addStretch(1);

    connect(stop_, &QPushButton::pressed, &controller_, &TeleopController::stop);
    connect(&controller_, &TeleopController::activeCommandChanged, this, &TeleopPad::refresh);
    connect(&controller_, &TeleopController::blockedReasonChanged, this, &TeleopPad::refresh);
    connect(&controller_, &TeleopController::armedChanged, this, &TeleopPad::refresh);
    refresh();
}

QPushButton *TeleopPad::makeButton(session::DriveCommand command, const QString &text)
{
    auto *button = new QPushButton(text, this);
    // The pad, not the button, takes the focus: a click arms the keys.
    button->setFocusPolicy(Qt::NoFocus);
    button->setMinimumSize(64, 40);
    connect(button, &QPushButton::pressed, this, [this, command] {
        setFocus(Qt::MouseFocusReason);
        controller_.press(command);
    });
    connect(button, &QPushButton::released, this, [this, command] { controller_.release(command); });
    buttons_.insert(command, button);
    return button;
}

// Armed and allowed to drive, the pad has the map's armed border
// (MapView::kArmedBorder).
void TeleopPad::paintEvent(QPaintEvent *event)
{
    QFrame::paintEvent(event);
    if (controller_.isArmed() && !controller_.isBlocked()) {
        QPainter painter(this);
        paintFrame(painter, rect(), MapView::kArmedBorder, armedColour(palette()));
    }
}

void TeleopPad::focusInEvent(QFocusEvent *event)
{
    QFrame::focusInEvent(event);
    refresh();
}

void TeleopPad::focusOutEvent(QFocusEvent *event)
{
    QFrame::focusOutEvent(event);
    refresh();
}

void TeleopPad::refresh()
{
    const bool blocked = controller_.isBlocked();
    for (QPushButton *button : std::as_const(buttons_)) {
        button->setEnabled(!blocked);
    }
    // The frame says at a glance whether the keys drive: raised and
    // highlighted while armed.
    setFrameShadow(controller_.isArmed() ? QFrame::Raised : QFrame::Sunken);
    setBackgroundRole(controller_.isArmed() ? QPalette::AlternateBase : QPalette::Window);
    setAutoFillBackground(controller_.isArmed());
    update();
    if (blocked) {
        status_->setText(tr("Driving disabled: %1").arg(controller_.blockedReason()));
    } else if (const auto command = controller_.activeCommand()) {
        status_->setText(tr("Driving: %1 (20 commands a second while held).").arg(session::driveCommandName(*command)));
    } else if (controller_.isArmed()) {
        status_->setText(tr("Keys drive: hold W A S D Q E or the arrows. Space or Esc stops."));
    } else {
        status_->setText(tr("Keys do not drive now: click the map or this pad first. Esc stops."));
    }
}

} // namespace ronny::widgets
