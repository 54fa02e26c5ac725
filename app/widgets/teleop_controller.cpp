#include "widgets/teleop_controller.hpp"

#include <QApplication>
#include <QKeyEvent>
#include <QWidget>
#include <QWindow>

namespace ronny::widgets {

TeleopController::TeleopController(QWidget *window, QObject *parent)
    : QObject(parent), window_(window), pacer_(this)
{
    clock_.start();
    connect(&pacer_, &teleop::CommandPacer::commandDue, this,
            [this](session::DriveCommand command) { emit frameReady(session::driveFrame(command)); });
    qApp->installEventFilter(this);
    connect(qApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState state) {
        if (state != Qt::ApplicationActive) {
            interrupt();
        }
    });
    // Focus moving to another window (ours or not) stops driving at once.
    connect(qApp, &QGuiApplication::focusWindowChanged, this, [this](QWindow *focused) {
        if (!window_ || focused != window_->windowHandle()) {
            interrupt();
        }
    });
    connect(qApp, &QApplication::focusChanged, this, &TeleopController::focusMoved);
}

TeleopController::~TeleopController() { qApp->removeEventFilter(this); }

std::optional<session::DriveCommand> TeleopController::commandForKey(int key)
{
    switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up: return session::DriveCommand::Forward;
    case Qt::Key_S:
    case Qt::Key_Down: return session::DriveCommand::Backward;
    case Qt::Key_A:
    case Qt::Key_Left: return session::DriveCommand::RotateLeft;
    case Qt::Key_D:
    case Qt::Key_Right: return session::DriveCommand::RotateRight;
    case Qt::Key_Q: return session::DriveCommand::ForwardLeft;
    case Qt::Key_E: return session::DriveCommand::ForwardRight;
    default: return std::nullopt;
    }
}

QList<TeleopController::KeyBinding> TeleopController::keyBindings()
{
    const auto drive = [](session::DriveCommand command) {
        return tr("drive %1 while held (map or pad focused)").arg(session::driveCommandName(command));
    };
    return {
        {tr("W or Up"), drive(session::DriveCommand::Forward)},
        {tr("S or Down"), drive(session::DriveCommand::Backward)},
        {tr("A or Left"), drive(session::DriveCommand::RotateLeft)},
        {tr("D or Right"), drive(session::DriveCommand::RotateRight)},
        {tr("Q"), drive(session::DriveCommand::ForwardLeft)},
        {tr("E"), drive(session::DriveCommand::ForwardRight)},
        {tr("Esc"), tr("Stop: stop sending and send the robot a stop (anywhere in the window)")},
        {tr("Space"), tr("Stop (map or pad focused; elsewhere Space is the widget's)")},
        {tr("Tab / Shift+Tab"), tr("next / previous control; click the map or the pad to drive")},
    };
}

void TeleopController::setDriveSurfaces(const QList<QWidget *> &surfaces)
{
    surfaces_.clear();
    for (QWidget *surface : surfaces) {
        surfaces_ << surface;
    }
    focusMoved();
}

bool TeleopController::isArmed() const
{
    for (const QWidget *focused = QApplication::focusWidget(); focused; focused = focused->parentWidget()) {
        for (const QPointer<QWidget> &surface : surfaces_) {
            if (surface == focused) {
                return true;
            }
        }
        if (focused->isWindow()) {
            break;
        }
    }
    return false;
}

void TeleopController::focusMoved()
{
    const bool armed = isArmed();
    if (armed == armed_) {
        return;
    }
    armed_ = armed;
    if (!armed) {
        interrupt(); // a held key may not drive on from a table
    }
    emit armedChanged(armed);
}

std::optional<session::DriveCommand> TeleopController::activeCommand() const
{
    return isBlocked() ? std::nullopt : held_.active();
}

std::optional<teleop::DriveSource> TeleopController::activeSource() const
{
    return isBlocked() ? std::nullopt : held_.activeSource();
}

void TeleopController::press(session::DriveCommand command)
{
    pressInput({teleop::DriveSource::Pad, static_cast<int>(command)}, command);
}

void TeleopController::release(session::DriveCommand command)
{
    releaseInput({teleop::DriveSource::Pad, static_cast<int>(command)});
}

void TeleopController::pressInput(teleop::DriveInput input, session::DriveCommand command)
{
    const auto before = activeCommand();
    held_.press(input, command, clock_.elapsed());
    heldChanged(before);
}

void TeleopController::releaseInput(teleop::DriveInput input)
{
    const auto before = activeCommand();
    held_.release(input, clock_.elapsed());
    heldChanged(before);
}

void TeleopController::releaseAll()
{
    const auto before = activeCommand();
    held_.releaseAll();
    heldChanged(before);
}

void TeleopController::stop()
{
    const auto before = activeCommand();
    held_.ignoreHeld();
    heldChanged(before);
    emit stopRequested();
}

void TeleopController::interrupt()
{
    if (activeCommand()) {
        stop();
        return;
    }
    const auto before = activeCommand();
    held_.ignoreHeld();
    heldChanged(before);
}

void TeleopController::setBlockedReason(const QString &reason)
{
    if (reason == blockedReason_) {
        return;
    }
    const auto before = activeCommand();
    blockedReason_ = reason;
    // Nothing held survives a block, nor its end: a key held through
    // autonomous mode must not start the robot the moment manual mode
    // returns.
    held_.ignoreHeld();
    heldChanged(before);
    emit blockedReasonChanged(reason);
}

void TeleopController::heldChanged(std::optional<session::DriveCommand> before)
{
    const auto now = activeCommand();
    pacer_.setCommand(now);
    if (now != before) {
        emit activeCommandChanged(now);
    }
}

bool TeleopController::belongsToWindow(QObject *object) const
{
    auto *widget = qobject_cast<QWidget *>(object);
    return widget && window_ && widget->window() == window_;
}

// True when the key was driving's (and so no widget's).
bool TeleopController::handleKey(QKeyEvent *event)
{
    const bool pressed = event->type() == QEvent::KeyPress;
    if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        return false;
    }
    if (event->key() == Qt::Key_Escape || (event->key() == Qt::Key_Space && isArmed())) {
        if (pressed && !event->isAutoRepeat()) {
            stop();
        }
        return true;
    }
    const auto command = commandForKey(event->key());
    if (!command) {
        return false;
    }
    if (!pressed) {
        // A release always counts (the key may have been pressed before the
        // focus moved), but only an armed window keeps it from the widget.
        if (!event->isAutoRepeat()) {
            releaseInput({teleop::DriveSource::Keyboard, event->key()});
        }
        return isArmed();
    }
    if (!isArmed()) {
        return false;
    }
    if (!event->isAutoRepeat()) {
        pressInput({teleop::DriveSource::Keyboard, event->key()}, *command);
    }
    return true;
}

bool TeleopController::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::WindowDeactivate:
        if (watched == window_) {
            interrupt();
        }
        return false;
    case QEvent::WindowStateChange:
        if (watched == window_ && window_->isMinimized()) {
            interrupt();
        }
        return false;
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
        // Seen once, at the widget the key goes to first; the same event
        // climbing to its parents is not a second key.
        if (auto *focused = QApplication::focusWidget();
            focused && watched != focused && watched->isWidgetType() &&
            static_cast<QWidget *>(watched)->isAncestorOf(focused)) {
            return false;
        }
        return belongsToWindow(watched) && handleKey(static_cast<QKeyEvent *>(event));
    default:
        return false;
    }
}

} // namespace ronny::widgets
