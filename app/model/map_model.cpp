#include "model/map_model.hpp"

#include <algorithm>

#include "model/ir_sensors.hpp"

namespace ronny::model {

namespace {
int indexOf(QPoint cell) { return cell.x() * MapModel::kSize + cell.y(); }

pose::MapSquare squareOf(QPoint cell) { return {cell.x(), cell.y()}; }

template <ronny_msg_id Id> QPoint cellOf(const ronny::Message &message)
{
    const auto &fields = as<Id>(message);
    return QPoint(fields.x, fields.y);
}

// The sensors' ranges as the pose library takes them.
std::array<pose::IrRange, RONNY_IR_COUNT> irRanges()
{
    std::array<pose::IrRange, RONNY_IR_COUNT> ranges{};
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const IrSensorInfo &info = irSensorInfo(sensor);
        ranges[static_cast<std::size_t>(sensor)] = {info.minimumMm, info.maximumMm};
    }
    return ranges;
}
} // namespace

MapModel::MapModel(QObject *parent) : QObject(parent)
{
    cells_.fill(CellState::Unexplored);
    estimator_.setSpeedChecked(false);
}

bool MapModel::inMap(QPoint cell)
{
    return cell.x() >= 0 && cell.x() < kSize && cell.y() >= 0 && cell.y() < kSize;
}

CellState MapModel::cell(QPoint cell) const
{
    return inMap(cell) ? cells_[indexOf(cell)] : CellState::Unexplored;
}

bool MapModel::seenWall(QPoint cell) const
{
    return inMap(cell) && cells_[indexOf(cell)] == CellState::Unexplored && seen_.isWall(squareOf(cell));
}

std::optional<QPoint> MapModel::robot() const
{
    if (!pose()) {
        return std::nullopt;
    }
    const pose::MapSquare square = pose()->square();
    return QPoint(square.x, square.y);
}

int MapModel::count(CellState state) const
{
    return static_cast<int>(std::count(cells_.begin(), cells_.end(), state));
}

void MapModel::beginBatch() { ++batchDepth_; }

void MapModel::endBatch()
{
    if (batchDepth_ > 0 && --batchDepth_ == 0 && changedInBatch_) {
        changedInBatch_ = false;
        emit changed();
    }
}

void MapModel::notifyChanged()
{
    if (batchDepth_ > 0) {
        changedInBatch_ = true;
        return;
    }
    emit changed();
}

void MapModel::noteData(QPoint cell)
{
    window_.include(cell);
    keepRobotInView();
}

void MapModel::noteDataChanged()
{
    ++revision_;
    notifyChanged();
}

void MapModel::keepRobotInView()
{
    // The window slides to the robot as to any data: the marker is always
    // in view while the pose is known (the estimate never leaves the area
    // where a maze can be, so it never drags the window off the maze).
    if (const auto square = robot(); square && inMap(*square) && window_.include(*square)) {
        ++revision_;
    }
}

bool MapModel::setCell(QPoint cell, CellState state)
{
    if (!inMap(cell)) {
        return false;
    }
    cells_[indexOf(cell)] = state;
    noteData(cell);
    noteDataChanged();
    return true;
}

bool MapModel::markDrivable(QPoint cell) { return setCell(cell, CellState::Drivable); }

bool MapModel::markWall(QPoint cell) { return setCell(cell, CellState::Wall); }

bool MapModel::markGoal(QPoint cell)
{
    if (!inMap(cell)) {
        return false;
    }
    // The goal is a drivable square with people in it: drawn red, driven on.
    goal_ = cell;
    cells_[indexOf(cell)] = CellState::Drivable;
    noteData(cell);
    noteDataChanged();
    return true;
}

pose::PoseEstimator::Verdict MapModel::apply(const ronny::Message &message, double seconds)
{
    lastSeconds_ = seconds;
    switch (ronny::idOf(message)) {
    case RONNY_MSG_MAPPED_SQUARE:
        markDrivable(cellOf<RONNY_MSG_MAPPED_SQUARE>(message));
        return {};
    case RONNY_MSG_MAPPED_WALL:
        markWall(cellOf<RONNY_MSG_MAPPED_WALL>(message));
        return {};
    case RONNY_MSG_MAPPED_GOAL:
        markGoal(cellOf<RONNY_MSG_MAPPED_GOAL>(message));
        return {};
    default:
        break;
    }
    const std::uint64_t segment = estimator_.segment();
    pose::PoseEstimator::Verdict verdict = estimator_.apply(message, seconds);
    if (verdict.poseChanged || estimator_.segment() != segment) {
        followPose();
    }
    return verdict;
}

void MapModel::followPose()
{
    if (const auto &now = pose()) {
        path_.add(now->xMm, now->yMm, estimator_.segment());
        keepRobotInView();
    }
    notifyChanged();
}

void MapModel::seeWithIr(const std::array<uint16_t, RONNY_IR_COUNT> &mm)
{
    const auto &now = pose();
    if (!now || !now->headingDeg || now->positionSource == pose::PoseSource::Unknown) {
        return;
    }
    static const std::array<pose::IrRange, RONNY_IR_COUNT> ranges = irRanges();
    if (seen_.add(pose::sightIrWalls(*now, mm, ranges))) {
        noteDataChanged();
    }
}

bool MapModel::moveRobot(QPoint cell)
{
    Msg<RONNY_MSG_POSITION> position;
    position.x = cell.x();
    position.y = cell.y();
    return inMap(cell) && apply(position, lastSeconds_).suspect.empty();
}

void MapModel::addOdometry(int distanceMm, std::optional<int> rotationDeg)
{
    if (rotationDeg) {
        Msg<RONNY_MSG_ODOMETRY> odometry;
        odometry.distance_mm = distanceMm;
        odometry.rotation_deg = *rotationDeg;
        apply(odometry, lastSeconds_);
    } else {
        Msg<RONNY_MSG_ODOMETRY_2015> odometry;
        odometry.distance_mm = distanceMm;
        apply(odometry, lastSeconds_);
    }
}

void MapModel::reset()
{
    cells_.fill(CellState::Unexplored);
    goal_.reset();
    path_.clear();
    seen_.clear();
    window_.reset();
    if (const auto &now = pose()) {
        path_.add(now->xMm, now->yMm, estimator_.segment());
    }
    keepRobotInView();
    noteDataChanged();
}

void MapModel::startSession(bool keepMap)
{
    estimator_.startSession();
    if (keepMap) {
        // The squares stay; the old path too, never joined to the new one
        // (the estimate's segment changed).
        noteDataChanged();
        return;
    }
    reset();
}

void MapModel::clear() { startSession(false); }

} // namespace ronny::model
