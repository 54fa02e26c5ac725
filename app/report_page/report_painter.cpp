#include "report_page/report_painter.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "report_page/mission_colours.hpp"
#include "report_page/page_column.hpp"
#include "report_page/page_layout.hpp"
#include "report_page/page_texts.hpp"

namespace ronny::report_page {

namespace {

constexpr double kEventLine = 24;
const QColor kUnexplored(0xb4, 0xb4, 0xb4);
const QColor kWall(0x20, 0x20, 0x20);
const QColor kGoal(0xd0, 0x1e, 0x1e);
const QColor kRescueDrive(0x2c, 0xa0, 0x2c, 150);
const QColor kStartArea(0x2c, 0xa0, 0x2c);

int paintHeader(QPainter &painter, const mission::Report &report)
{
    painter.setPen(Qt::black);
    const int flags = Qt::AlignLeft | Qt::AlignVCenter;
    int cut = drawFitted(painter, QRectF(kHeaderBox.left(), kHeaderBox.top(), kHeaderBox.width(), 46), flags,
                         QStringLiteral("Ronny mission report"), pageFont(34, true));
    cut += drawFitted(painter, QRectF(kHeaderBox.left(), kHeaderBox.top() + 52, kHeaderBox.width(), 26), flags,
                      recordingText(report), pageFont(18));
    cut += drawFitted(painter, QRectF(kHeaderBox.left(), kHeaderBox.top() + 94, kHeaderBox.width(), 44), flags,
                      headlineText(report), pageFont(30, true));
    return cut;
}

QColor squareColour(const mission::Mission &mission, int x, int y)
{
    if (mission.goal && mission.goal->x == x && mission.goal->y == y)
        return kGoal;
    switch (mission.map.at({x, y})) {
    case mission::MissionMap::Cell::Drivable: return Qt::white;
    case mission::MissionMap::Cell::Wall: return kWall;
    case mission::MissionMap::Cell::Unknown: break;
    }
    return kUnexplored;
}

void paintSquares(QPainter &painter, const mission::Mission &mission, const MapFrame &frame)
{
    painter.setPen(QPen(QColor(0xc8, 0xc8, 0xc8), 1));
    for (int x = frame.squares.left(); x <= frame.squares.right(); ++x) {
        for (int y = frame.squares.top(); y <= frame.squares.bottom(); ++y) {
            painter.setBrush(squareColour(mission, x, y));
            painter.drawRect(frame.square(x, y));
        }
    }
    // The start area, outlined: where the mission begins and must end.
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(kStartArea, 3, Qt::DashLine));
    painter.drawRect(frame.square(mission::kStartArea.x, mission::kStartArea.y).adjusted(3, 3, -3, -3));
}

void paintPaths(QPainter &painter, const mission::Mission &mission, const pose::PoseTrack &path, const MapFrame &frame)
{
    painter.setBrush(Qt::NoBrush);
    // The rescue drive, square to square, under the driven path.
    if (mission.rescuePath.size() > 1) {
        QPolygonF rescue;
        for (const mission::Square &square : mission.rescuePath)
            rescue << frame.square(square.x, square.y).center();
        painter.setPen(QPen(kRescueDrive, std::max(4.0, frame.cell / 5), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.drawPolyline(rescue);
    }
    painter.setPen(
        QPen(kDrivenPathColour, std::max(2.0, frame.cell / 14), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    for (std::size_t run = 0; run < path.runCount(); ++run) {
        QPolygonF line;
        for (std::size_t i = path.runBegin(run); i < path.runEnd(run); ++i)
            line << frame.atMm(path.points()[i].xMm, path.points()[i].yMm);
        painter.drawPolyline(line);
    }
}

int paintMap(QPainter &painter, const mission::Report &report, const pose::PoseTrack &path)
{
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(kMapBox);
    painter.setPen(Qt::black);
    if (!report.mission) {
        return drawFitted(painter, kMapBox, Qt::AlignCenter, QStringLiteral("No map: no mission"), pageFont(20));
    }
    const MapFrame frame = mapFrameOf(*report.mission);
    painter.save();
    painter.setClipRect(kMapBox);
    paintSquares(painter, *report.mission, frame);
    paintPaths(painter, *report.mission, path, frame);
    painter.restore();
    painter.setPen(Qt::black);
    return drawFitted(painter, QRectF(kMapBox.left(), kMapBox.bottom() + 6, kMapBox.width(), 24), Qt::AlignLeft,
                      QStringLiteral("North up. Blue: the path driven; green: the rescue drive; red: the goal."),
                      pageFont(15));
}

int paintFigures(QPainter &painter, const mission::Report &report)
{
    PageColumn column(painter, kFiguresBox);
    for (const QString &line : figureTexts(report))
        column.add(line, pageFont(19), 10);
    return column.cut();
}

// The phases on one bar, each as long as it lasted, named where there is
// room; the first and last time under it.
int paintPhaseBar(QPainter &painter, const mission::Report &report)
{
    painter.setPen(Qt::black);
    int cut = drawFitted(painter, QRectF(kMargin, kPhaseBar.top() - 40, 600, 32), Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("Phases"), pageFont(20, true));
    if (!report.mission || report.mission->phases.empty())
        return cut;
    const std::vector<mission::PhaseSpan> &phases = report.mission->phases;
    const uint64_t begin = phases.front().beginUs;
    const uint64_t recordingEnd = report.lengthS ? static_cast<uint64_t>(*report.lengthS * 1e6) : begin + 1;
    const uint64_t end = std::max(begin + 1, phases.back().endUs.value_or(std::max(recordingEnd, phases.back().beginUs)));
    const double scale = kPhaseBar.width() / static_cast<double>(end - begin);
    const QFont nameFont = pageFont(14);
    const QFontMetricsF metrics(nameFont, painter.device());
    painter.setFont(nameFont);
    for (const mission::PhaseSpan &span : phases) {
        const double left = kPhaseBar.left() + static_cast<double>(span.beginUs - begin) * scale;
        const double right = kPhaseBar.left() + static_cast<double>(span.endUs.value_or(end) - begin) * scale;
        const QRectF piece(left, kPhaseBar.top(), std::max(1.0, right - left), kPhaseBar.height());
        painter.fillRect(piece, phaseColour(span.phase));
        // A phase too short for its name shows only its colour (the list
        // of events names it with its time).
        const QString name = QString::fromUtf8(mission::phaseText(span.phase));
        if (metrics.horizontalAdvance(name) + 6 < piece.width()) {
            painter.setPen(Qt::white);
            painter.drawText(piece, Qt::AlignCenter, name);
        }
    }
    painter.setPen(Qt::black);
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(kPhaseBar);
    const QRectF under(kPhaseBar.left(), kPhaseBar.bottom() + 4, kPhaseBar.width() / 2, 22);
    cut += drawFitted(painter, under, Qt::AlignLeft, pageSeconds(static_cast<double>(begin) / 1e6), pageFont(14));
    cut += drawFitted(painter, under.translated(kPhaseBar.width() / 2, 0), Qt::AlignRight,
                      pageSeconds(static_cast<double>(end) / 1e6), pageFont(14));
    return cut;
}

// The events in two columns, as many as the box holds; the rest counted.
PaintedPage paintEvents(QPainter &painter, const mission::Report &report)
{
    PaintedPage painted;
    painter.setPen(Qt::black);
    painted.textsCut += drawFitted(painter, QRectF(kMargin, kEventsBox.top() - 40, 600, 32),
                                   Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("Events"), pageFont(20, true));
    const std::vector<EventLine> lines = eventLines(report);
    const int perColumn = static_cast<int>(kEventsBox.height() / kEventLine) - 1;
    const double columnWidth = kEventsBox.width() / 2 - 10;
    const std::size_t room = static_cast<std::size_t>(2 * perColumn);
    const std::size_t more = lines.size() > room ? lines.size() - room : 0; // counted under the columns
    const std::size_t shown = lines.size() - more;
    for (std::size_t i = 0; i < shown; ++i) {
        const int column = static_cast<int>(i) / perColumn;
        const int row = static_cast<int>(i) % perColumn;
        const QRectF line(kEventsBox.left() + column * (columnWidth + 20), kEventsBox.top() + row * kEventLine,
                          columnWidth, kEventLine);
        painter.fillRect(QRectF(line.left(), line.top() + 7, 10, 10), eventColour(lines[i].kind));
        painter.setPen(Qt::black);
        painted.textsCut += drawFitted(painter, line.adjusted(16, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter,
                                       lines[i].text, pageFont(15));
    }
    painted.eventsNotShown = static_cast<int>(more + report.eventsDropped);
    if (painted.eventsNotShown > 0) {
        painted.textsCut += drawFitted(
            painter, QRectF(kEventsBox.left(), kEventsBox.bottom() - kEventLine, kEventsBox.width(), kEventLine),
            Qt::AlignLeft | Qt::AlignVCenter,
            QStringLiteral("... and %1 more events (ronny report --json lists them all)").arg(painted.eventsNotShown),
            pageFont(15));
    }
    return painted;
}

int paintFooter(QPainter &painter, const mission::Report &report)
{
    PageColumn column(painter, kFooterBox);
    painter.setPen(QPen(QColor(0x80, 0x80, 0x80), 1));
    painter.drawLine(kFooterBox.topLeft() - QPointF(0, 8), kFooterBox.topRight() - QPointF(0, 8));
    for (const QString &line : footerTexts(report))
        column.add(line, pageFont(15), 4);
    return column.cut();
}

} // namespace

PaintedPage paintReport(QPainter &painter, const mission::Report &report, const pose::PoseTrack &path)
{
    painter.fillRect(QRect(QPoint(0, 0), kPageSize), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    PaintedPage painted = paintEvents(painter, report);
    painted.textsCut += paintHeader(painter, report) + paintMap(painter, report, path) +
                        paintFigures(painter, report) + paintPhaseBar(painter, report) + paintFooter(painter, report);
    return painted;
}

} // namespace ronny::report_page
