#include "widgets/teleop_controller.hpp"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QWindow>
#include <QWidget>

namespace ronny::widgets {

TeleopController::TeleopController(QWidget *window, QObject *parent)
    : QObject(parent), window_(window), repeat_(this)
{
    repeat_.setTimerType(Qt::PreciseTimer);
    repeat_.setInterval(kRepeatIntervalMs);
    connect(&repeat_, &QTimer::timeout, this, &TeleopController::sendActive);
    qApp->installEventFilter(this);
    connect(qApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState state) {
        if (state != Qt::ApplicationActive) {
            releaseAll();
        }
    });
    // Focus moving to another window (ours or not) stops driving at once.
    connect(qApp, &QGuiApplication::focusWindowChanged, this, [this](QWindow *focused) {
        if (!window_ || focused != window_->windowHandle()) {
            releaseAll();
        }
    });
}

TeleopController::~TeleopController() { qApp->removeEventFilter(this); }

std::optional<link::DriveCommand> TeleopController::commandForKey(int key)
{
    switch (key) {
    case Qt::Key_W:
    case Qt::Key_Up: return link::DriveCommand::Forward;
    case Qt::Key_S:
    case Qt::Key_Down: return link::DriveCommand::Backward;
    case Qt::Key_A:
    case Qt::Key_Left: return link::DriveCommand::RotateLeft;
    case Qt::Key_D:
    case Qt::Key_Right: return link::DriveCommand::RotateRight;
    case Qt::Key_Q: return link::DriveCommand::ForwardLeft;
    case Qt::Key_E: return link::DriveCommand::ForwardRight;
    default: return std::nullopt;
    }
}

std::optional<link::DriveCommand> TeleopController::activeCommand() const
{
    if (held_.isEmpty() || isBlocked()) {
        return std::nullopt;
    }
    return held_.constLast();
}

void TeleopController::press(link::DriveCommand command)
{
    const auto before = activeCommand();
    held_.removeAll(command);
    held_.append(command);
    heldChanged(before);
}

void TeleopController::release(link::DriveCommand command)
{
    const auto before = activeCommand();
    held_.removeAll(command);
    heldChanged(before);
}

void TeleopController::releaseAll()
{
    const auto before = activeCommand();
    held_.clear();
    heldChanged(before);
}

void TeleopController::setBlockedReason(const QString &reason)
{
    if (reason == blockedReason_) {
        return;
    }
    const auto before = activeCommand();
    blockedReason_ = reason;
    // Nothing held survives a block: a key held through autonomous mode must
    // not start the robot the moment manual mode returns.
    if (isBlocked()) {
        held_.clear();
    }
    heldChanged(before);
    emit blockedReasonChanged(reason);
}

void TeleopController::heldChanged(std::optional<link::DriveCommand> before)
{
    const auto now = activeCommand();
    if (now == before) {
        return;
    }
    if (!now) {
        repeat_.stop();
    } else {
        // A new command goes out at once and restarts the 50 ms rhythm.
        sendActive();
        repeat_.start();
    }
    emit activeCommandChanged(now);
}

void TeleopController::sendActive()
{
    if (const auto command = activeCommand()) {
        emit frameReady(link::driveFrame(*command));
    } else {
        repeat_.stop();
    }
}

bool TeleopController::belongsToWindow(QObject *object) const
{
    auto *widget = qobject_cast<QWidget *>(object);
    return widget && window_ && widget->window() == window_;
}

bool TeleopController::isTextInput(QObject *object)
{
    for (QObject *o = object; o; o = o->parent()) {
        if (qobject_cast<QLineEdit *>(o) || qobject_cast<QAbstractSpinBox *>(o) ||
            qobject_cast<QTextEdit *>(o) || qobject_cast<QPlainTextEdit *>(o)) {
            return true;
        }
        if (auto *combo = qobject_cast<QComboBox *>(o); combo && combo->isEditable()) {
            return true;
        }
        if (o->isWidgetType() && static_cast<QWidget *>(o)->isWindow()) {
            break;
        }
    }
    return false;
}

bool TeleopController::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::WindowDeactivate:
        if (watched == window_) {
            releaseAll();
        }
        return false;
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
        break;
    default:
        return false;
    }
    if (!belongsToWindow(watched)) {
        return false;
    }
    auto *keyEvent = static_cast<QKeyEvent *>(event);
    const auto command = commandForKey(keyEvent->key());
    if (!command || keyEvent->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        return false;
    }
    const bool typing = isTextInput(watched);
    if (event->type() == QEvent::KeyRelease) {
        // A release always counts (the key may have been pressed before
        // the focus moved into a text field), but typing keeps its key.
        if (!keyEvent->isAutoRepeat()) {
            release(*command);
        }
        return !typing;
    }
    if (typing) {
        return false;
    }
    if (!keyEvent->isAutoRepeat()) {
        press(*command);
    }
    return true;
}

} // namespace ronny::widgets
