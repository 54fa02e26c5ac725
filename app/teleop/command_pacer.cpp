#include "teleop/command_pacer.hpp"

namespace ronny::teleop {

CommandPacer::CommandPacer(QObject *parent) : QObject(parent), timer_(this)
{
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(kIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &CommandPacer::slot);
}

void CommandPacer::setCommand(std::optional<session::DriveCommand> command)
{
    command_ = command;
    // The timer runs one slot past the last send: while it runs, the next
    // command waits for its slot.
    if (command_ && !timer_.isActive()) {
        emit commandDue(*command_);
        timer_.start();
    }
}

void CommandPacer::slot()
{
    if (command_) {
        emit commandDue(*command_);
    } else {
        timer_.stop();
    }
}

} // namespace ronny::teleop
