// A drive the bring-up makes for the person: one drive command at the 20 Hz
// rhythm of manual driving (teleop::CommandPacer) for a set time, then the
// stop, so a step's movement is the same every time (the coast test's run
// up, or a short drive where no keyboard is at hand).
#ifndef RONNY_STATION_BRINGUP_DRIVE_HPP
#define RONNY_STATION_BRINGUP_DRIVE_HPP

#include <QObject>
#include <QTimer>

#include "session/command_frames.hpp"
#include "teleop/command_pacer.hpp"

namespace ronny::session {
class Session;
}

namespace ronny::station {

class BringupDrive : public QObject {
    Q_OBJECT
public:
    explicit BringupDrive(session::Session &session, QObject *parent = nullptr);

    // Drives `command` for `ms`, then sends the stop; false when the link
    // does not take drive commands now.
    bool start(session::DriveCommand command, int ms);
    bool driving() const { return length_.isActive(); }

signals:
    // The stop went out.
    void stopped();

private:
    void finish();

    session::Session &session_;
    teleop::CommandPacer pacer_;
    QTimer length_;
};

} // namespace ronny::station

#endif
