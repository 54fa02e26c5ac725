#include "model/station_models.hpp"

namespace ronny::model {

namespace {
template <ronny_msg_id Id> QPoint cellOf(const ronny::Message &message)
{
    const auto &fields = as<Id>(message);
    return QPoint(fields.x, fields.y);
}
} // namespace

StationModels::StationModels(QObject *parent) : QObject(parent) {}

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
    plausibility_.reset();
}

void StationModels::startSession(bool keepMap)
{
    if (!keepMap) {
        map_.clear();
    }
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
    QString suspect = plausibilityChecked_ ? plausibility_.suspectReason(event.message, seconds) : QString();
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
    case RONNY_MSG_POSITION:
        map_.moveRobot(cellOf<RONNY_MSG_POSITION>(message));
        break;
    case RONNY_MSG_MAPPED_SQUARE:
        map_.markDrivable(cellOf<RONNY_MSG_MAPPED_SQUARE>(message));
        break;
    case RONNY_MSG_MAPPED_WALL:
        map_.markWall(cellOf<RONNY_MSG_MAPPED_WALL>(message));
        break;
    case RONNY_MSG_MAPPED_GOAL:
        map_.markGoal(cellOf<RONNY_MSG_MAPPED_GOAL>(message));
        break;
    case RONNY_MSG_AUTONOMOUS_MODE:
        robot_.setMode(RobotMode::Autonomous);
        break;
    case RONNY_MSG_MANUAL_MODE:
        robot_.setMode(RobotMode::Manual);
        break;
    case RONNY_MSG_SENSOR_RELAY:
        robot_.setDistances(as<RONNY_MSG_SENSOR_RELAY>(message).mm);
        break;
    case RONNY_MSG_SENSOR_READINGS: // the 2015 communication unit relays 0x40
        robot_.setDistances(as<RONNY_MSG_SENSOR_READINGS>(message).mm);
        break;
    case RONNY_MSG_ODOMETRY: {
        const auto &odometry = as<RONNY_MSG_ODOMETRY>(message);
        robot_.addOdometry(odometry.distance_mm, odometry.rotation_deg);
        map_.addOdometry(odometry.distance_mm, odometry.rotation_deg);
        break;
    }
    case RONNY_MSG_ODOMETRY_2015: {
        const int distanceMm = as<RONNY_MSG_ODOMETRY_2015>(message).distance_mm;
        robot_.addOdometry(distanceMm, 0);
        map_.addOdometry(distanceMm, std::nullopt);
        break;
    }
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

} // namespace ronny::model
