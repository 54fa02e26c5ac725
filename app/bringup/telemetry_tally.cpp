#include "bringup/telemetry_tally.hpp"

namespace ronny::bringup {

void TelemetryTally::markOdometry()
{
    distanceMm_ = 0;
    rotationUnits_ = 0;
    odometryRelays_ = 0;
}

void TelemetryTally::onMessage(const ronny::Message &message, uint64_t timeUs, bool sent)
{
    lastTimeUs_ = timeUs;
    if (sent)
        return;
    switch (ronny::idOf(message)) {
    case RONNY_MSG_ODOMETRY: {
        const auto &odometry = ronny::as<RONNY_MSG_ODOMETRY>(message);
        distanceMm_ += odometry.distance_mm;
        rotationUnits_ += odometry.rotation_deg;
        ++odometryRelays_;
        break;
    }
    case RONNY_MSG_SENSOR_RELAY:
        ir_ = ronny::as<RONNY_MSG_SENSOR_RELAY>(message).mm;
        break;
    case RONNY_MSG_TAPE_REFERENCE:
        tapeReference_ = ronny::as<RONNY_MSG_TAPE_REFERENCE>(message).value;
        ++tapeReferences_;
        break;
    case RONNY_MSG_TAPE_FOUND:
        ++tapeFound_;
        break;
    case RONNY_MSG_AUTONOMOUS_MODE:
        autonomous_ = true;
        break;
    case RONNY_MSG_MANUAL_MODE:
        autonomous_ = false;
        break;
    case RONNY_MSG_MISSION_PHASE:
        phase_ = ronny::as<RONNY_MSG_MISSION_PHASE>(message).phase;
        break;
    default:
        break;
    }
}

} // namespace ronny::bringup
