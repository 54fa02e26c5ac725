// The 20 Hz rhythm of the drive commands: one timer for every input, so the
// robot gets a command every 50 ms while something drives, whatever the
// platform's key auto-repeat does (the robot stops by itself when commands
// stop, so the rhythm is what keeps it moving).
//
// A command set after a pause of a slot or more goes out at once; one set
// within a slot of the last send (a new direction, a repeated key) waits
// for the slot, so commands never go out faster than 20 Hz. Clearing the
// command stops the sending at once.
#ifndef RONNY_TELEOP_COMMAND_PACER_HPP
#define RONNY_TELEOP_COMMAND_PACER_HPP

#include <QObject>
#include <QTimer>
#include <optional>

#include "session/command_frames.hpp"

namespace ronny::teleop {

class CommandPacer : public QObject {
    Q_OBJECT
public:
    static constexpr int kIntervalMs = 50; // 20 Hz

    explicit CommandPacer(QObject *parent = nullptr);

    void setCommand(std::optional<session::DriveCommand> command);
    std::optional<session::DriveCommand> command() const { return command_; }

signals:
    void commandDue(ronny::session::DriveCommand command);

private:
    void slot();

    QTimer timer_;
    std::optional<session::DriveCommand> command_;
};

} // namespace ronny::teleop

#endif
