#include "model/mission_model.hpp"

namespace ronny::model {

MissionModel::MissionModel(QObject *parent) : QObject(parent) {}

void MissionModel::apply(const std::vector<recording::TimedEvent> &events,
                         const std::vector<std::pair<std::size_t, QString>> &suspect)
{
    if (events.empty())
        return;
    const std::size_t before = tracker_.timeline().added();
    auto next = suspect.begin();
    for (std::size_t i = 0; i < events.size(); ++i) {
        if (next != suspect.end() && next->first == i) {
            tracker_.noteSuspect(events[i].timeUs, next->second.toStdString());
            ++next;
            continue;
        }
        tracker_.apply(events[i]);
    }
    signalChanges(before);
}

void MissionModel::noteLinkLost(const QString &why)
{
    const std::size_t before = tracker_.timeline().added();
    tracker_.noteLink(tracker_.latestUs().value_or(0), false, why.toStdString());
    signalChanges(before);
}

void MissionModel::setJudgeInputs(const mission::JudgeInputs &inputs)
{
    tracker_.setJudgeInputs(inputs);
    emit changed();
}

void MissionModel::setSquaresDrivable(std::optional<int> squares)
{
    tracker_.setSquaresDrivable(squares);
    emit changed();
}

void MissionModel::clear()
{
    // The judge's inputs and the maze belong to the session, not to the
    // events: a replay's rewind keeps them.
    const mission::JudgeInputs judge = tracker_.judgeInputs();
    const std::optional<int> drivable = tracker_.squaresDrivable();
    forgetEvents();
    tracker_.setJudgeInputs(judge);
    tracker_.setSquaresDrivable(drivable);
    emit timelineChanged();
    emit changed();
}

void MissionModel::startSession()
{
    forgetEvents();
    emit timelineChanged();
    emit changed();
}

void MissionModel::forgetEvents()
{
    tracker_.clear();
    signalledEndUs_.reset();
}

void MissionModel::signalChanges(std::size_t eventsBefore)
{
    if (tracker_.timeline().added() != eventsBefore)
        emit timelineChanged();
    emit changed();
    const mission::Mission *mission = tracker_.currentMission();
    if (mission && mission->endedUs && mission->endedUs != signalledEndUs_) {
        signalledEndUs_ = mission->endedUs;
        emit missionEnded();
    }
}

} // namespace ronny::model
