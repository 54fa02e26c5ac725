#include "runscore/run_start.hpp"

namespace ronny::runscore {

void RunStart::apply(const recording::TimedEvent &timed)
{
    if (startUs_ || timed.event.isError || timed.direction != recording::Direction::Received) {
        return;
    }
    const ronny::Message &message = timed.event.message;
    switch (ronny::idOf(message)) {
    case RONNY_MSG_AUTONOMOUS_MODE:
        lastAutonomousUs_ = timed.timeUs;
        break;
    case RONNY_MSG_MANUAL_MODE:
        lastAutonomousUs_.reset();
        break;
    case RONNY_MSG_ODOMETRY:
        if (lastAutonomousUs_ && (as<RONNY_MSG_ODOMETRY>(message).distance_mm != 0 ||
                                  as<RONNY_MSG_ODOMETRY>(message).rotation_deg != 0)) {
            startUs_ = lastAutonomousUs_;
        }
        break;
    case RONNY_MSG_ODOMETRY_2015:
        if (lastAutonomousUs_ && as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm != 0) {
            startUs_ = lastAutonomousUs_;
        }
        break;
    default:
        break;
    }
}

} // namespace ronny::runscore
