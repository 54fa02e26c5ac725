// The mission report on one page: the map the robot built with the path it
// drove and its rescue drive, the result, mapping and rescue time and the
// score by the competition's rules, the phases on a time bar, the events
// with their times, collisions and suspect frames, the distance driven, the
// regulator settings in force, the versions, and the recording's damage.
// Drawn from a mission::Report (the one `ronny report --json` prints) onto
// any QPainter (page_layout.hpp has the page); report_files.hpp writes it
// as PNG and PDF. The page is paper: black on white whatever the window's
// palette. Needs a QGuiApplication (fonts).
#ifndef RONNY_REPORT_PAGE_REPORT_PAINTER_HPP
#define RONNY_REPORT_PAGE_REPORT_PAINTER_HPP

#include <QColor>

#include "mission/report.hpp"
#include "pose/pose_track.hpp"

class QPainter;

namespace ronny::report_page {

// The colour of the path driven on the map (tests look for it).
const QColor kDrivenPathColour(0x1e, 0x50, 0xe6);

struct PaintedPage {
    int textsCut = 0;       // texts that did not fit their place (0 on a good page)
    int eventsNotShown = 0; // events beyond what the page holds (counted on it)
};

// Paints the page into [0, kPageSize] of `painter`.
PaintedPage paintReport(QPainter &painter, const mission::Report &report, const pose::PoseTrack &path);

} // namespace ronny::report_page

#endif
