// Where things lie on the report page: A4 portrait at 150 dpi (a PNG of the
// page is kPageSize pixels), the boxes of its parts, and where each square
// of the robot's map is drawn in the map box. In one place, so that what
// draws the page and what checks a drawn page (the tests: the path at the
// squares the robot drove) agree.
#ifndef RONNY_REPORT_PAGE_PAGE_LAYOUT_HPP
#define RONNY_REPORT_PAGE_PAGE_LAYOUT_HPP

#include <QPoint>
#include <QPointF>
#include <QRect>
#include <QRectF>
#include <QSize>

#include "mission/mission_tracker.hpp"

namespace ronny::report_page {

constexpr int kPageDpi = 150;
constexpr QSize kPageSize(1240, 1754); // A4 at 150 dpi
constexpr double kMargin = 70;

const QRectF kHeaderBox(kMargin, kMargin, kPageSize.width() - 2 * kMargin, 150);
const QRectF kMapBox(kMargin, 250, 600, 600);
const QRectF kFiguresBox(kMargin + 630, 250, kPageSize.width() - 2 * kMargin - 630, 640);
const QRectF kPhaseBar(kMargin, 960, kPageSize.width() - 2 * kMargin, 44);
const QRectF kEventsBox(kMargin, 1090, kPageSize.width() - 2 * kMargin, 470);
const QRectF kFooterBox(kMargin, 1580, kPageSize.width() - 2 * kMargin, kPageSize.height() - kMargin - 1580);

// The map's squares on the page: rows (x) down, columns (y) to the right,
// so the robot's north is up.
struct MapFrame {
    QPointF topLeft; // of square `first`
    double cell = 1; // a square's side in pixels
    QPoint first;    // (x, y) of the top-left square drawn
    QRect squares;   // the squares drawn: x in left..right, y in top..bottom

    QRectF square(int x, int y) const;
    // A point of the map frame (millimetres, pose.hpp) on the page.
    QPointF atMm(double xMm, double yMm) const;
};

// The squares worth drawing (what the map knows, the start area and the
// goal, one square around), as large as the map box holds them.
MapFrame mapFrameOf(const mission::Mission &mission);

} // namespace ronny::report_page

#endif
