#include "model/map_window.hpp"

#include <algorithm>

namespace ronny::model {

namespace {
constexpr int kCentredOrigin = MapWindow::kStartCoordinate - MapWindow::kWindowSize / 2;
}

MapWindow::MapWindow() { reset(); }

void MapWindow::reset()
{
    origin_ = QPoint(kCentredOrigin, kCentredOrigin);
    bounds_ = QRect();
}

bool MapWindow::contains(QPoint cell) const
{
    return cell.x() >= origin_.x() && cell.x() < origin_.x() + kWindowSize &&
           cell.y() >= origin_.y() && cell.y() < origin_.y() + kWindowSize;
}

// The least movement of a window [origin, origin + 16] so that it covers
// [low, high] (which must span at most 17 cells), within 0..kMaxOrigin.
int MapWindow::slideAxis(int origin, int low, int high)
{
    const int lowestOrigin = high - (kWindowSize - 1);
    const int moved = std::clamp(origin, lowestOrigin, low);
    return std::clamp(moved, 0, kMaxOrigin);
}

bool MapWindow::include(QPoint cell)
{
    const QRect single(cell, cell);
    bounds_ = bounds_.isNull() ? single : bounds_.united(single);

    const QPoint before = origin_;
    // QRect::right()/bottom() are inclusive, matching our inclusive cells.
    const bool rowsFit = bounds_.width() <= kWindowSize;
    const bool columnsFit = bounds_.height() <= kWindowSize;
    const int row = rowsFit ? slideAxis(origin_.x(), bounds_.left(), bounds_.right())
                            : slideAxis(origin_.x(), cell.x(), cell.x());
    const int column = columnsFit ? slideAxis(origin_.y(), bounds_.top(), bounds_.bottom())
                                  : slideAxis(origin_.y(), cell.y(), cell.y());
    origin_ = QPoint(row, column);
    return origin_ != before;
}

} // namespace ronny::model
