#include "widgets/run_overlay_plot.hpp"

#include <QLocale>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <functional>

#include "widgets/axis_ticks.hpp"
#include "widgets/palette_colours.hpp"
#include "widgets/sensor_plot.hpp"

namespace ronny::widgets {

namespace {
constexpr double kOverlayMarginLeft = 56;
constexpr double kOverlayMarginRight = 12;
constexpr double kOverlayMarginTop = 22;
constexpr double kOverlayPaneGap = 30;
constexpr double kOverlayMarginBottom = 28;

using runscore::TracePoint;

// Polylines through the points that `include` keeps (a gap where it keeps
// none), in pixels; points that fall in one pixel column are squeezed to
// that column's first, lowest, highest and last, so a long run draws as
// fast as a short one.
std::vector<QPolygonF> polylinesOf(const std::vector<TracePoint> &points, const std::function<bool(const TracePoint &)> &include,
                               const std::function<QPointF(const TracePoint &)> &at)
{
    std::vector<QPolygonF> lines;
    QPolygonF line;
    QPolygonF column; // the points of the current pixel column
    const auto flushColumn = [&] {
        if (column.isEmpty()) {
            return;
        }
        const auto [low, high] = std::minmax_element(column.begin(), column.end(),
                                                     [](const QPointF &a, const QPointF &b) { return a.y() < b.y(); });
        line << column.front() << *low << *high << column.back();
        column.clear();
    };
    const auto endLine = [&] {
        flushColumn();
        if (line.size() > 1) {
            lines.push_back(line);
        }
        line.clear();
    };
    for (const TracePoint &point : points) {
        if (!include(point)) {
            endLine();
            continue;
        }
        const QPointF p = at(point);
        if (!column.isEmpty() && std::floor(column.front().x()) != std::floor(p.x())) {
            flushColumn();
        }
        column << p;
    }
    endLine();
    return lines;
}

bool inRange(uint16_t mm) { return mm != RONNY_IR_BELOW_RANGE && mm != RONNY_IR_ABOVE_RANGE; }

double secondsOf(const runscore::RunTrace &trace, const TracePoint &point)
{
    return (static_cast<double>(point.timeUs) - static_cast<double>(trace.alignUs())) / 1e6;
}
} // namespace

RunOverlayPlot::RunOverlayPlot(QWidget *parent) : QWidget(parent) { setAutoFillBackground(false); }

QColor RunOverlayPlot::runColour(int index, const QPalette &palette) { return seriesColor(index % kMaxRuns, palette); }

void RunOverlayPlot::setRuns(QList<OverlayRun> runs)
{
    runs_ = std::move(runs);
    from_ = 0;
    to_ = 1;
    errorLimit_ = 20;
    bool any = false;
    for (const OverlayRun &run : std::as_const(runs_)) {
        for (const TracePoint &point : run.trace->points) {
            const double t = secondsOf(*run.trace, point);
            from_ = any ? std::min(from_, t) : t;
            to_ = any ? std::max(to_, t) : t;
            any = true;
            if (point.error.regulated()) {
                errorLimit_ = std::max(errorLimit_, std::abs(static_cast<double>(point.error.errorMm)));
            }
        }
    }
    if (to_ <= from_) {
        to_ = from_ + 1;
    }
    errorLimit_ = std::ceil(errorLimit_ / 10) * 10;
    update();
}

void RunOverlayPlot::setSensor(int sensor)
{
    sensor_ = std::clamp(sensor, 0, RONNY_IR_COUNT - 1);
    irHigh_ = 100;
    for (const OverlayRun &run : std::as_const(runs_)) {
        for (const TracePoint &point : run.trace->points) {
            const uint16_t mm = point.mm[static_cast<std::size_t>(sensor_)];
            if (inRange(mm)) {
                irHigh_ = std::max(irHigh_, static_cast<double>(mm));
            }
        }
    }
    irHigh_ = std::ceil(irHigh_ / 50) * 50;
    update();
}

double RunOverlayPlot::xOf(const QRectF &area, double seconds) const
{
    return area.left() + (seconds - from_) / (to_ - from_) * area.width();
}

int RunOverlayPlot::legendHeight() const
{
    return static_cast<int>(runs_.size()) * (fontMetrics().height() + 4) + 8;
}

void RunOverlayPlot::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    paintPlot(painter, rect());
}

QImage RunOverlayPlot::exportImage()
{
    QImage image(size() + QSize(0, legendHeight()), QImage::Format_RGB32);
    image.fill(palette().base().color());
    QPainter painter(&image);
    paintPlot(painter, rect());
    drawLegend(painter, QRectF(0, height(), width(), legendHeight()));
    return image;
}

void RunOverlayPlot::paintPlot(QPainter &painter, const QRect &bounds) const
{
    painter.setRenderHint(QPainter::Antialiasing);
    const double width = std::max(1.0, bounds.width() - kOverlayMarginLeft - kOverlayMarginRight);
    const double both = std::max(2.0, bounds.height() - kOverlayMarginTop - kOverlayPaneGap - kOverlayMarginBottom);
    Pane error{QRectF(kOverlayMarginLeft, kOverlayMarginTop, width, both * 0.55), -errorLimit_, errorLimit_,
               tr("regulator error e (mm): left of the line > 0")};
    Pane ir{QRectF(kOverlayMarginLeft, error.area.bottom() + kOverlayPaneGap, width, both * 0.45), 0, irHigh_,
            tr("IR %1 (mm)").arg(QString::fromLatin1(ronny_ir_sensor_name(static_cast<unsigned>(sensor_))).replace(u'_', u' '))};
    drawPane(painter, error, true);
    drawPane(painter, ir, false);
    drawTimeAxis(painter, ir.area);
}

void RunOverlayPlot::drawPane(QPainter &painter, const Pane &pane, bool errorPane) const
{
    const QColor text = palette().text().color();
    painter.setPen(QPen(mixedColour(palette().base().color(), text, 0.35), 1));
    painter.drawRect(pane.area);
    const double step = niceStep(pane.high - pane.low, std::max(2, static_cast<int>(pane.area.height() / 28)));
    const auto yOf = [&pane](double value) {
        return pane.area.bottom() - (value - pane.low) / (pane.high - pane.low) * pane.area.height();
    };
    for (const double tick : ticksIn(pane.low, pane.high, step)) {
        const double y = yOf(tick);
        painter.setPen(QPen(mixedColour(palette().base().color(), text, tick == 0 ? 0.55 : 0.15), 1));
        painter.drawLine(QPointF(pane.area.left(), y), QPointF(pane.area.right(), y));
        painter.setPen(text);
        painter.drawText(QRectF(0, y - 9, kOverlayMarginLeft - 6, 18), Qt::AlignRight | Qt::AlignVCenter,
                         QLocale().toString(tick, 'f', 0));
    }
    painter.setPen(text);
    painter.drawText(QRectF(pane.area.left(), pane.area.top() - 20, pane.area.width(), 18),
                     Qt::AlignLeft | Qt::AlignBottom, pane.title);
    painter.save();
    painter.setClipRect(pane.area);
    for (const OverlayRun &run : std::as_const(runs_)) {
        const runscore::RunTrace &trace = *run.trace;
        const auto at = [&](const TracePoint &point) {
            const double value = errorPane ? point.error.errorMm : point.mm[static_cast<std::size_t>(sensor_)];
            return QPointF(xOf(pane.area, secondsOf(trace, point)), yOf(value));
        };
        const auto shown = [&](const TracePoint &point) {
            return errorPane ? point.error.regulated() : inRange(point.mm[static_cast<std::size_t>(sensor_)]);
        };
        painter.setPen(QPen(run.colour, 1.0));
        for (const QPolygonF &line : polylinesOf(trace.points, shown, at)) {
            painter.drawPolyline(line);
        }
        if (errorPane) { // the scored straights, thick
            painter.setPen(QPen(run.colour, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            for (const QPolygonF &line : polylinesOf(trace.points, [](const TracePoint &p) { return p.onStraight; }, at)) {
                painter.drawPolyline(line);
            }
        }
    }
    painter.restore();
}

void RunOverlayPlot::drawTimeAxis(QPainter &painter, const QRectF &area) const
{
    const double step = niceStep(to_ - from_, std::max(2, static_cast<int>(area.width() / 90)));
    painter.setPen(palette().text().color());
    for (const double tick : ticksIn(from_, to_, step)) {
        const double x = xOf(area, tick);
        painter.drawLine(QPointF(x, area.bottom()), QPointF(x, area.bottom() + 4));
        painter.drawText(QRectF(x - 45, area.bottom() + 5, 90, 18), Qt::AlignHCenter | Qt::AlignTop,
                         timeTickLabel(tick, step));
    }
    painter.drawText(QRectF(area.left(), area.top() - 20, area.width(), 18), Qt::AlignRight | Qt::AlignBottom,
                     tr("time since the start button"));
}

void RunOverlayPlot::drawLegend(QPainter &painter, const QRectF &box) const
{
    const int line = fontMetrics().height() + 4;
    double y = box.top() + 4;
    for (const OverlayRun &run : std::as_const(runs_)) {
        painter.setPen(QPen(run.colour, 3));
        painter.drawLine(QPointF(box.left() + 10, y + line / 2.0), QPointF(box.left() + 34, y + line / 2.0));
        painter.setPen(palette().text().color());
        painter.drawText(QRectF(box.left() + 42, y, box.width() - 50, line), Qt::AlignLeft | Qt::AlignVCenter,
                         run.label);
        y += line;
    }
}

} // namespace ronny::widgets
