#include "model/robot_state.hpp"

#include <cstdlib>

namespace ronny::model {

const char *robotModeName(RobotMode mode)
{
    switch (mode) {
    case RobotMode::Unknown: return "unknown";
    case RobotMode::Autonomous: return "autonomous";
    case RobotMode::Manual: return "manual";
    }
    return "?";
}

RobotState::RobotState(QObject *parent) : QObject(parent) {}

void RobotState::beginBatch() { ++batchDepth_; }

void RobotState::endBatch()
{
    if (batchDepth_ > 0 && --batchDepth_ == 0 && changedInBatch_) {
        changedInBatch_ = false;
        emit changed();
    }
}

void RobotState::notifyChanged()
{
    if (batchDepth_ > 0) {
        changedInBatch_ = true;
        return;
    }
    emit changed();
}

void RobotState::clear()
{
    setMode(RobotMode::Unknown);
    distances_.reset();
    totalDistanceMm_ = 0;
    totalRotationDeg_ = 0;
    odometerMm_ = 0;
    busHealth_.reset();
    tapeFoundCount_ = 0;
    tapeReference_.reset();
    busErrorReports_ = 0;
    lastUnknownBusHeader_.reset();
    notifyChanged();
}

void RobotState::setMode(RobotMode mode)
{
    if (mode == mode_) {
        return;
    }
    mode_ = mode;
    emit modeChanged(mode_);
    notifyChanged();
}

void RobotState::setDistances(const Distances &distances)
{
    distances_ = distances;
    notifyChanged();
}

void RobotState::addOdometry(int distanceMm, int rotationDeg)
{
    totalDistanceMm_ += distanceMm;
    odometerMm_ += std::abs(distanceMm);
    totalRotationDeg_ += rotationDeg;
    notifyChanged();
}

void RobotState::setBusHealth(const BusHealth &health)
{
    busHealth_ = health;
    notifyChanged();
}

void RobotState::noteTapeFound()
{
    ++tapeFoundCount_;
    notifyChanged();
}

void RobotState::setTapeReference(int value)
{
    tapeReference_ = value;
    notifyChanged();
}

void RobotState::noteBusErrorReport(int busHeader)
{
    ++busErrorReports_;
    lastUnknownBusHeader_ = busHeader;
    notifyChanged();
}

} // namespace ronny::model
