// Manual driving: turns held keys and held on-screen buttons into drive
// commands repeated at 20 Hz (the robot stops by itself when commands stop,
// so holding is what keeps it moving), and the Stop.
//
// Rules:
// - keys drive only while driving is armed: the keyboard focus is on a
//   drive surface (the map or the teleop pad). Anywhere else (tables,
//   lists, spin boxes, sliders, text fields) every key is that widget's;
// - the first command goes out at once, then every 50 ms while held;
// - releasing the key stops sending at once;
// - with several keys held, the one pressed last drives;
// - Stop (Esc anywhere in the window, Space while armed, the pad's button)
//   forgets every held input, stops sending and sends the robot a stop;
// - an interruption (focus leaving the drive surfaces or the window, the
//   window minimised or closed) does the same when something was driving;
// - while blocked (autonomous mode, no link) nothing is sent.
#ifndef RONNY_WIDGETS_TELEOP_CONTROLLER_HPP
#define RONNY_WIDGETS_TELEOP_CONTROLLER_HPP

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QTimer>
#include <QVector>
#include <optional>

#include "session/command_frames.hpp"

class QKeyEvent;
class QWidget;

namespace ronny::widgets {

class TeleopController : public QObject {
    Q_OBJECT
public:
    static constexpr int kRepeatIntervalMs = 50; // 20 Hz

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

    // Held inputs; a source is a key code or an on-screen button's command.
    void press(session::DriveCommand command);
    void release(session::DriveCommand command);
    void releaseAll();
    // The user's Stop: releaseAll() and stopRequested(), always.
    void stop();
    // Something took the keyboard or the window away: as stop() when a
    // command was being sent, else releaseAll().
    void interrupt();

    // Empty reason: driving allowed.
    void setBlockedReason(const QString &reason);
    QString blockedReason() const { return blockedReason_; }
    bool isBlocked() const { return !blockedReason_.isEmpty(); }
    std::optional<session::DriveCommand> activeCommand() const;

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
    void sendActive();
    void heldChanged(std::optional<session::DriveCommand> before);

    QWidget *window_;
    QList<QPointer<QWidget>> surfaces_;
    QTimer repeat_;
    QVector<session::DriveCommand> held_; // in order of pressing; last one drives
    QString blockedReason_;
    bool armed_ = false;
};

} // namespace ronny::widgets

#endif
