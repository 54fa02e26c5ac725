// Manual driving in the window: turns held keys, held on-screen buttons
// (and a gamepad, through pressInput) into drive commands repeated at 20 Hz
// (teleop::CommandPacer), and the Stop. Which held input drives is
// teleop::HeldInputs' rule.
//
// Rules:
// - keys drive only while driving is armed: the keyboard focus is on a
//   drive surface (the map or the teleop pad). Anywhere else (tables,
//   lists, spin boxes, sliders, text fields) every key is that widget's;
// - the first command goes out at once, then every 50 ms while held, from
//   one timer: the platform's key auto-repeat changes nothing;
// - releasing the key stops sending at once;
// - with several keys held, the one pressed last drives;
// - Stop (Esc anywhere in the window, Space while armed, the pad's button)
//   stops sending and sends the robot a stop; the keys and buttons still
//   held are ignored until released and pressed again;
// - an interruption (focus leaving the drive surfaces or the window, the
//   window minimised or closed) does the same when something was driving;
// - while blocked (autonomous mode, no link) nothing is sent, and what is
//   held when a block begins or ends is ignored until pressed again.
#ifndef RONNY_WIDGETS_TELEOP_CONTROLLER_HPP
#define RONNY_WIDGETS_TELEOP_CONTROLLER_HPP

#include <QByteArray>
#include <QElapsedTimer>
#include <QList>
#include <QObject>
#include <QPointer>
#include <optional>

#include "session/command_frames.hpp"
#include "teleop/command_pacer.hpp"
#include "teleop/held_inputs.hpp"

class QKeyEvent;
class QWidget;

namespace ronny::widgets {

class TeleopController : public QObject {
    Q_OBJECT
public:
    static constexpr int kRepeatIntervalMs = teleop::CommandPacer::kIntervalMs;

    // Keys are watched for `window` (and its children) through an event
    // filter on the application.
    explicit TeleopController(QWidget *window, QObject *parent = nullptr);
    ~TeleopController() override;

    static std::optional<session::DriveCommand> commandForKey(int key);
    // Each drive key and the Stop keys with what they do, for the help.
    struct KeyBinding {
        QString keys;
        QString action;
    };
    static QList<KeyBinding> keyBindings();

    // The widgets whose keyboard focus arms driving (and their children).
    void setDriveSurfaces(const QList<QWidget *> &surfaces);
    bool isArmed() const;

    // The on-screen pad's buttons, held and released.
    void press(session::DriveCommand command);
    void release(session::DriveCommand command);
    // Any input (a key, a button, a gamepad's stick), held and released.
    void pressInput(teleop::DriveInput input, session::DriveCommand command);
    void releaseInput(teleop::DriveInput input);
    // Forgets every held input, as if all were released.
    void releaseAll();
    // The user's Stop: stopRequested(), always; what is held now is
    // ignored until released and pressed again.
    void stop();
    // Something took the keyboard or the window away: as stop() when a
    // command was being sent; else what is held is ignored all the same.
    void interrupt();

    // Empty reason: driving allowed.
    void setBlockedReason(const QString &reason);
    QString blockedReason() const { return blockedReason_; }
    bool isBlocked() const { return !blockedReason_.isEmpty(); }
    std::optional<session::DriveCommand> activeCommand() const;
    // Which kind of input drives now, if any.
    std::optional<teleop::DriveSource> activeSource() const;

signals:
    void frameReady(const QByteArray &frame);
    // Send the robot a stop now (the session knows the frame, if any).
    void stopRequested();
    void activeCommandChanged(std::optional<ronny::session::DriveCommand> command);
    void blockedReasonChanged(const QString &reason);
    void armedChanged(bool armed);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool belongsToWindow(QObject *object) const;
    bool handleKey(QKeyEvent *event);
    void focusMoved();
    void heldChanged(std::optional<session::DriveCommand> before);

    QWidget *window_;
    QList<QPointer<QWidget>> surfaces_;
    QElapsedTimer clock_;
    teleop::HeldInputs held_;
    teleop::CommandPacer pacer_;
    QString blockedReason_;
    bool armed_ = false;
};

} // namespace ronny::widgets

#endif
