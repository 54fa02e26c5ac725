// Manual driving: turns held keys and held on-screen buttons into drive
// commands repeated at 20 Hz (the robot stops by itself when commands stop,
// so holding is what keeps it moving).
//
// Rules:
// - the first command goes out at once, then every 50 ms while held;
// - releasing the key, or the window losing focus, stops sending at once;
// - with several keys held, the one pressed last drives;
// - while blocked (autonomous mode, no link) nothing is sent;
// - keys typed into a text field (line edit, spin box, editable combo) are
//   text, never driving.
#ifndef RONNY_WIDGETS_TELEOP_CONTROLLER_HPP
#define RONNY_WIDGETS_TELEOP_CONTROLLER_HPP

#include <QByteArray>
#include <QObject>
#include <QTimer>
#include <QVector>
#include <optional>

#include "link/command_frames.hpp"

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

    static std::optional<link::DriveCommand> commandForKey(int key);

    // Held inputs; a source is a key code or an on-screen button's command.
    void press(link::DriveCommand command);
    void release(link::DriveCommand command);
    void releaseAll();

    // Empty reason: driving allowed.
    void setBlockedReason(const QString &reason);
    QString blockedReason() const { return blockedReason_; }
    bool isBlocked() const { return !blockedReason_.isEmpty(); }
    std::optional<link::DriveCommand> activeCommand() const;

signals:
    void frameReady(const QByteArray &frame);
    void activeCommandChanged(std::optional<ronny::link::DriveCommand> command);
    void blockedReasonChanged(const QString &reason);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool belongsToWindow(QObject *object) const;
    static bool isTextInput(QObject *object);
    void sendActive();
    void heldChanged(std::optional<link::DriveCommand> before);

    QWidget *window_;
    QTimer repeat_;
    QVector<link::DriveCommand> held_; // in order of pressing; last one drives
    QString blockedReason_;
};

} // namespace ronny::widgets

#endif
