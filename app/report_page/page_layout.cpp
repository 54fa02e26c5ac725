#include "report_page/page_layout.hpp"

#include <algorithm>
#include <cmath>

#include "pose/map_area.hpp"

namespace ronny::report_page {

namespace {

QRect squareRect(const mission::Square &square) { return QRect(QPoint(square.x, square.y), QSize(1, 1)); }

// QRect's x/y hold the map's x (row) and y (column).
QRect knownSquares(const mission::Mission &mission)
{
    QRect known = squareRect(mission::kStartArea) | squareRect(mission::kStartSquare);
    for (int x = 0; x < mission::MissionMap::kSize; ++x) {
        for (int y = 0; y < mission::MissionMap::kSize; ++y) {
            if (mission.map.at({x, y}) != mission::MissionMap::Cell::Unknown)
                known |= squareRect({x, y});
        }
    }
    if (mission.goal)
        known |= squareRect(*mission.goal);
    for (const mission::Square &square : mission.rescuePath)
        known |= squareRect(square);
    return known.adjusted(-1, -1, 1, 1);
}

} // namespace

QRectF MapFrame::square(int x, int y) const
{
    return QRectF(topLeft + QPointF((y - first.y()) * cell, (x - first.x()) * cell), QSizeF(cell, cell));
}

QPointF MapFrame::atMm(double xMm, double yMm) const
{
    // A square's centre is at (400 x, 400 y) mm.
    return topLeft + QPointF((yMm / pose::kSquareMm - first.y() + 0.5) * cell,
                             (xMm / pose::kSquareMm - first.x() + 0.5) * cell);
}

MapFrame mapFrameOf(const mission::Mission &mission)
{
    const QRect known = knownSquares(mission);
    MapFrame frame;
    frame.squares = known;
    // Rows go down the page: the rect's width (x, rows) is the drawn height.
    frame.cell = std::floor(std::min(kMapBox.width() / known.height(), kMapBox.height() / known.width()));
    frame.first = known.topLeft();
    const QSizeF drawn(known.height() * frame.cell, known.width() * frame.cell);
    frame.topLeft = kMapBox.center() - QPointF(drawn.width() / 2, drawn.height() / 2);
    return frame;
}

} // namespace ronny::report_page
