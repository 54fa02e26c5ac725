#include "model/station_models.hpp"

namespace ronny::model {

StationModels::StationModels(QObject *parent) : QObject(parent) { map_.setSpeedChecked(plausibilityChecked_); }

void StationModels::setPlausibilityChecked(bool checked)
{
    plausibilityChecked_ = checked;
    map_.setSpeedChecked(checked);
}

void StationModels::apply(std::vector<recording::TimedEvent> events)
{
    map_.beginBatch();
    robot_.beginBatch();
    std::vector<std::pair<std::size_t, QString>> suspects;
    for (std::size_t i = 0; i < events.size(); ++i) {
        QString reason = applyReceived(events[i]);
        if (!reason.isEmpty()) {
            suspects.emplace_back(i, std::move(reason));
        }
    }
    robot_.endBatch();
    map_.endBatch();
    testRun_.endBatch();
    tuning_.apply(events);
    mission_.apply(events, suspects);
    const auto added = static_cast<int>(events.size());
    log_.add(std::move(events));
    // The log may have dropped old rows to make room: count from its end.
    const int firstRow = log_.rowCount() - added;
    for (const auto &[index, reason] : suspects) {
        log_.markSuspect(firstRow + static_cast<int>(index), reason);
    }
}

void StationModels::clear()
{
    map_.clear();
    clearAllButTheMap();
}

void StationModels::clearAllButTheMap()
{
    robot_.clear();
    history_.clear();
    log_.clear();
    tuning_.clear();
    testRun_.clear();
    mission_.clear();
}

void StationModels::startSession(bool keepMap)
{
    map_.startSession(keepMap);
    clearAllButTheMap();
    mission_.startSession();
    stats_.reset();
}

QString StationModels::applyReceived(const recording::TimedEvent &timed)
{
    if (timed.direction != recording::Direction::Received) {
        return {};
    }
    const ronny::Event &event = timed.event;
    if (event.isError) {
        stats_.addError(event.error);
        return {};
    }
    stats_.addMessages(1);
    const double seconds = static_cast<double>(timed.timeUs) / 1e6;
    QString suspect = plausibilityChecked_ ? plausibility_.suspectReason(event.message) : QString();
    // The map first: the pose estimate refuses what the robot cannot have
    // done (pose_estimator.hpp), and then no other model takes it either.
    if (suspect.isEmpty()) {
        suspect = QString::fromStdString(map_.apply(event.message, seconds).suspect);
    }
    if (!suspect.isEmpty()) {
        stats_.addSuspect();
        return suspect;
    }
    history_.add(seconds, event);
    testRun_.add(timed);
    applyMessage(event.message);
    return {};
}

void StationModels::applyMessage(const ronny::Message &message)
{
    switch (ronny::idOf(message)) {
    case RONNY_MSG_AUTONOMOUS_MODE:
        robot_.setMode(RobotMode::Autonomous);
        break;
    case RONNY_MSG_MANUAL_MODE:
        robot_.setMode(RobotMode::Manual);
        break;
    case RONNY_MSG_MISSION_PHASE: {
        // The phase tells where the switch is: a robot switched to manual
        // before the link opened says so only in its answer to the
        // station's request for the phase (0xCC).
        const uint8_t phase = as<RONNY_MSG_MISSION_PHASE>(message).phase;
        const bool manual = phase == RONNY_PHASE_MANUAL || phase == RONNY_PHASE_ABORTED_MANUAL_SWITCH;
        robot_.setMode(manual ? RobotMode::Manual : RobotMode::Autonomous);
        break;
    }
    case RONNY_MSG_SENSOR_RELAY:
        applyDistances(as<RONNY_MSG_SENSOR_RELAY>(message).mm);
        break;
    case RONNY_MSG_SENSOR_READINGS: // the 2015 communication unit relays 0x40
        applyDistances(as<RONNY_MSG_SENSOR_READINGS>(message).mm);
        break;
    case RONNY_MSG_ODOMETRY: {
        const auto &odometry = as<RONNY_MSG_ODOMETRY>(message);
        robot_.addOdometry(odometry.distance_mm, odometry.rotation_deg);
        break;
    }
    case RONNY_MSG_ODOMETRY_2015:
        robot_.addOdometry(as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm, 0);
        break;
    case RONNY_MSG_TAPE_FOUND:
        robot_.noteTapeFound();
        break;
    case RONNY_MSG_TAPE_REFERENCE:
        robot_.setTapeReference(as<RONNY_MSG_TAPE_REFERENCE>(message).value);
        break;
    case RONNY_MSG_BUS_HEALTH: {
        const auto &health = as<RONNY_MSG_BUS_HEALTH>(message);
        robot_.setBusHealth({health.arbitration_lost, health.retries, health.dropped_frames, health.uart_overruns});
        break;
    }
    case RONNY_MSG_COMM_ERROR_REPORT:
        robot_.noteBusErrorReport(as<RONNY_MSG_COMM_ERROR_REPORT>(message).bus_header);
        break;
    default:
        // PC -> robot commands: nothing to show.
        break;
    }
}

void StationModels::applyDistances(const RobotState::Distances &mm)
{
    robot_.setDistances(mm);
    // In manual mode the robot maps nothing: the station maps what its
    // sensors see.
    if (robot_.mode() == RobotMode::Manual) {
        map_.seeWithIr(mm);
    }
}

} // namespace ronny::model
