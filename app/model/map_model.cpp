#include "model/map_model.hpp"

#include <algorithm>
#include <cstdlib>

namespace ronny::model {

const char *headingName(Heading heading)
{
    switch (heading) {
    case Heading::North: return "north";
    case Heading::East: return "east";
    case Heading::South: return "south";
    case Heading::West: return "west";
    }
    return "?";
}

double headingDegrees(Heading heading)
{
    switch (heading) {
    case Heading::North: return 0.0;
    case Heading::West: return 90.0;
    case Heading::South: return 180.0;
    case Heading::East: return 270.0;
    }
    return 0.0;
}

namespace {
int indexOf(QPoint cell) { return cell.x() * MapModel::kSize + cell.y(); }

// The heading of a move from `from` to `to`; the larger component wins when
// the robot jumped diagonally (a lost position message).
Heading headingOfMove(QPoint from, QPoint to, Heading previous)
{
    const int rows = to.x() - from.x();
    const int columns = to.y() - from.y();
    if (rows == 0 && columns == 0) {
        return previous;
    }
    if (std::abs(rows) >= std::abs(columns)) {
        return rows < 0 ? Heading::North : Heading::South;
    }
    return columns > 0 ? Heading::East : Heading::West;
}
} // namespace

MapModel::MapModel(QObject *parent) : QObject(parent) { cells_.fill(CellState::Unexplored); }

bool MapModel::inMap(QPoint cell)
{
    return cell.x() >= 0 && cell.x() < kSize && cell.y() >= 0 && cell.y() < kSize;
}

CellState MapModel::cell(QPoint cell) const
{
    return inMap(cell) ? cells_[indexOf(cell)] : CellState::Unexplored;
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

void MapModel::noteData(QPoint cell) { window_.include(cell); }

void MapModel::noteDataChanged()
{
    ++revision_;
    notifyChanged();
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

bool MapModel::moveRobot(QPoint cell)
{
    if (!inMap(cell)) {
        return false;
    }
    if (robot_) {
        heading_ = headingOfMove(*robot_, cell, heading_);
    }
    robot_ = cell;
    estimate_.snapTo(cell, odometryTurns_ ? std::nullopt : std::optional<double>(headingDegrees(heading_)));
    if (path_.isEmpty() || path_.constLast() != cell) {
        path_.append(cell);
    }
    noteData(cell);
    noteDataChanged();
    return true;
}

void MapModel::addOdometry(int distanceMm, std::optional<int> rotationDeg)
{
    if (distanceMm == 0 && rotationDeg.value_or(0) == 0 && estimate_.pose()) {
        return;
    }
    odometryTurns_ = odometryTurns_ || rotationDeg.has_value();
    estimate_.drive(distanceMm, rotationDeg.value_or(0));
    notifyChanged();
}

void MapModel::clear()
{
    robot_.reset();
    heading_ = Heading::North;
    estimate_.clear();
    odometryTurns_ = false;
    reset();
}

void MapModel::reset()
{
    cells_.fill(CellState::Unexplored);
    goal_.reset();
    path_.clear();
    window_.reset();
    if (robot_) {
        path_.append(*robot_);
        noteData(*robot_);
    }
    noteDataChanged();
}

} // namespace ronny::model
