#include "station/bringup_drive.hpp"

#include "session/session.hpp"

namespace ronny::station {

BringupDrive::BringupDrive(session::Session &session, QObject *parent) : QObject(parent), session_(session)
{
    length_.setSingleShot(true);
    connect(&length_, &QTimer::timeout, this, &BringupDrive::finish);
    connect(&pacer_, &teleop::CommandPacer::commandDue, this,
            [&session](session::DriveCommand command) { session.send(session::driveFrame(command)); });
}

bool BringupDrive::start(session::DriveCommand command, int ms)
{
    if (!session_.canSend() || !session_.driveRefusal().isEmpty())
        return false;
    length_.start(ms);
    pacer_.setCommand(command);
    return true;
}

void BringupDrive::finish()
{
    pacer_.setCommand(std::nullopt);
    session_.sendStop();
    emit stopped();
}

} // namespace ronny::station
