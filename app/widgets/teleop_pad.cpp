#include "widgets/teleop_pad.hpp"

#include <QGridLayout>
#include <QPainter>
#include <QStyle>
#include <QVBoxLayout>

#include "widgets/map_view.hpp"
#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

TeleopPad::TeleopPad(TeleopController &controller, QWidget *parent)
    : QFrame(parent), controller_(controller), stop_(new QPushButton(this)), status_(new QLabel(this)),
      stripStatus_(new ElidedLabel(this)), grid_(new QGridLayout)
{
    setFocusPolicy(Qt::StrongFocus);
    setFrameShape(QFrame::StyledPanel);
    setLineWidth(2);
    setToolTip(tr("Click here or on the map (or Tab here) to drive with the keys."));
    status_->setWordWrap(true);
    grid_->addWidget(makeButton(session::DriveCommand::ForwardLeft, tr("Q\nfwd left")), 0, 0);
    grid_->addWidget(makeButton(session::DriveCommand::Forward, tr("W\nforward")), 0, 1);
    grid_->addWidget(makeButton(session::DriveCommand::ForwardRight, tr("E\nfwd right")), 0, 2);
    grid_->addWidget(makeButton(session::DriveCommand::RotateLeft, tr("A\nrotate left")), 1, 0);
    grid_->addWidget(makeButton(session::DriveCommand::Backward, tr("S\nbackward")), 1, 1);
    grid_->addWidget(makeButton(session::DriveCommand::RotateRight, tr("D\nrotate right")), 1, 2);
    stop_->setFocusPolicy(Qt::NoFocus);
    QFont bold = stop_->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.25);
    stop_->setFont(bold);
    stop_->setToolTip(tr("Stop sending and send the robot a stop"));
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(grid_);
    layout->addStretch(1);
    arrange();

    connect(stop_, &QPushButton::pressed, &controller_, &TeleopController::stop);
    connect(&controller_, &TeleopController::activeCommandChanged, this, &TeleopPad::refresh);
    connect(&controller_, &TeleopController::blockedReasonChanged, this, &TeleopPad::refresh);
    connect(&controller_, &TeleopController::armedChanged, this, &TeleopPad::refresh);
    refresh();
}

void TeleopPad::setCompact(bool compact)
{
    if (compact == compact_) {
        return;
    }
    compact_ = compact;
    arrange();
    refresh();
    emit compactChanged(compact_);
}

// Whole: the six drive buttons, Stop under them as wide as all three and
// twice a button's height (the biggest control), the status line under it.
// Compact: Stop on one line with the status beside it on one line too
// (elided where the column is narrow, all of it in its tooltip).
void TeleopPad::arrange()
{
    for (QPushButton *button : std::as_const(buttons_)) {
        button->setVisible(!compact_);
    }
    grid_->removeWidget(stop_);
    grid_->removeWidget(status_);
    grid_->removeWidget(stripStatus_);
    status_->setVisible(!compact_);
    stripStatus_->setVisible(compact_);
    // The strip keeps only a narrow margin: every pixel of it is the
    // sensors' and the tabs' below.
    const int margin = compact_ ? 3 : style()->pixelMetric(QStyle::PM_LayoutTopMargin);
    layout()->setContentsMargins(margin * 2, margin, margin * 2, margin);
    if (compact_) {
        stop_->setText(tr("STOP (Space / Esc)"));
        stop_->setMinimumHeight(0);
        stop_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
        grid_->addWidget(stop_, 2, 0, 1, 1, Qt::AlignTop);
        grid_->addWidget(stripStatus_, 2, 1, 1, 2);
    } else {
        stop_->setText(tr("STOP\nSpace / Esc"));
        stop_->setMinimumHeight(48);
        stop_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        grid_->addWidget(stop_, 2, 0, 1, 3);
        grid_->addWidget(status_, 3, 0, 1, 3);
    }
    updateGeometry();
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
    status_->setText(statusLine());
    stripStatus_->setText(status_->text());
}

QString TeleopPad::statusLine() const
{
    if (controller_.isBlocked()) {
        return tr("Driving disabled: %1").arg(controller_.blockedReason());
    }
    if (const auto command = controller_.activeCommand()) {
        return tr("Driving: %1 (20 commands a second while held).").arg(session::driveCommandName(*command));
    }
    if (controller_.isArmed()) {
        return tr("Keys drive: hold W A S D Q E or the arrows. Space or Esc stops.");
    }
    return tr("Keys do not drive now: click the map or this pad first. Esc stops.");
}

} // namespace ronny::widgets
