#include "widgets/sensor_plot.hpp"

#include "widgets/axis_ticks.hpp"
#include "widgets/palette_colours.hpp"

#include <QFile>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace ronny::widgets {

namespace {
// Between a tick mark and its label, and between two labels in a row.
constexpr double kTickLength = 3;
constexpr double kLabelGap = 5;
constexpr double kWheelZoomPerNotch = 1.25;
constexpr double kWheelNotch = 120; // angleDelta units of one notch
constexpr double kMinSpanSeconds = 0.5;
// The axes reach 5 % above the highest value shown.
constexpr double kAxisHeadroom = 1.05;
// The PNG export: wide enough to read on a page or a slide.
constexpr int kExportWidth = 1600;
constexpr int kExportHeight = 600;

using PointIt = std::vector<QPointF>::const_iterator;

PointIt firstAtOrAfter(PointIt begin, PointIt end, double seconds)
{
    return std::lower_bound(begin, end, seconds, [](const QPointF &point, double t) { return point.x() < t; });
}

PointIt firstAtOrAfter(const std::vector<QPointF> &points, double seconds)
{
    return firstAtOrAfter(points.begin(), points.end(), seconds);
}

std::size_t indexOf(const std::vector<QPointF> &points, PointIt it)
{
    return static_cast<std::size_t>(it - points.begin());
}

// Closes the run being built and starts a new one.
void breakLine(std::vector<QPolygonF> &lines)
{
    if (!lines.back().isEmpty()) {
        lines.emplace_back();
    }
}
} // namespace

QColor seriesColor(int series, const QPalette &palette)
{
    // Blue, green, crimson, purple, orange, and the driven distance in the
    // text's own darkness (it has the second axis; it must never fade).
    static const QColor onLight[model::SensorHistory::kSeriesCount] = {
        QColor(0x1f, 0x5f, 0xb4), QColor(0x1b, 0x7a, 0x1b), QColor(0xb0, 0x00, 0x3c),
        QColor(0x7b, 0x3f, 0xb0), QColor(0xb8, 0x5c, 0x00), QColor(0x00, 0x00, 0x00)};
    static const QColor onDark[model::SensorHistory::kSeriesCount] = {
        QColor(0x6c, 0xb4, 0xff), QColor(0x5c, 0xd6, 0x5c), QColor(0xff, 0x5c, 0x8a),
        QColor(0xc9, 0x9c, 0xff), QColor(0xff, 0xb0, 0x4d), QColor(0xff, 0xff, 0xff)};
    const int index = std::clamp(series, 0, model::SensorHistory::kSeriesCount - 1);
    return isDarkPalette(palette) ? onDark[index] : onLight[index];
}

SensorPlot::SensorPlot(const model::SensorHistory &history, QWidget *parent) : QWidget(parent), history_(history)
{
    visible_.fill(true);
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    // Paused, the picture stays as it was: new data repaints nothing.
    connect(&history_, &model::SensorHistory::changed, this, [this] {
        if (!frozen_) {
            throttle_.request();
            updateReadout(); // the view moved under the cursor
        }
    });
}

TimeRange SensorPlot::viewRange() const
{
    if (frozen_) {
        return *frozen_;
    }
    const double end = std::max(history_.lastTime(), spanSeconds_);
    return {end - spanSeconds_, end};
}

void SensorPlot::freeze()
{
    if (!frozen_) {
        frozen_ = viewRange();
        frozenDataEnd_ = history_.lastTime();
        emit frozenChanged(true);
    }
}

void SensorPlot::follow()
{
    if (frozen_) {
        spanSeconds_ = frozen_->span();
        frozen_.reset();
        emit frozenChanged(false);
        update();
        updateReadout();
    }
}

void SensorPlot::setFrozenRange(TimeRange range)
{
    if (range.span() < kMinSpanSeconds) {
        range.to = range.from + kMinSpanSeconds;
    }
    const bool wasFrozen = isFrozen();
    frozen_ = range;
    if (!wasFrozen) {
        frozenDataEnd_ = history_.lastTime();
        emit frozenChanged(true);
    }
    update();
    updateReadout(); // zoomed or panned: another time under the cursor
}

void SensorPlot::zoom(double factor, double atSeconds)
{
    const TimeRange range = viewRange();
    const double span = std::max(kMinSpanSeconds, range.span() / factor);
    const double share = range.span() > 0 ? (atSeconds - range.from) / range.span() : 1;
    setFrozenRange({atSeconds - share * span, atSeconds - share * span + span});
}

void SensorPlot::pan(double seconds)
{
    const TimeRange range = viewRange();
    setFrozenRange({range.from + seconds, range.to + seconds});
}

void SensorPlot::setSeriesVisible(int series, bool visible)
{
    visible_[static_cast<std::size_t>(series)] = visible;
    update();
    updateReadout();
}

void SensorPlot::setCursorTime(std::optional<double> seconds)
{
    if (seconds) {
        const QRectF area = plotArea();
        const TimeRange range = viewRange();
        setCursorX(area.left() + (*seconds - range.from) / range.span() * area.width());
    } else {
        setCursorX(std::nullopt);
    }
}

std::optional<double> SensorPlot::cursorTime() const
{
    return cursorX_ ? std::optional<double>(secondsAtX(*cursorX_)) : std::nullopt;
}

void SensorPlot::setCursorX(std::optional<double> x)
{
    cursorX_ = x;
    update();
    updateReadout();
}

void SensorPlot::updateReadout()
{
    const QString text = cursorText();
    if (text != readout_) {
        readout_ = text;
        emit readoutChanged(readout_);
    }
}

QString SensorPlot::cursorText() const
{
    const std::optional<double> at = cursorTime();
    if (!at) {
        return {};
    }
    QStringList parts;
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        if (!isSeriesVisible(series)) {
            continue;
        }
        const double value = history_.valueAt(series, *at);
        const QString shown = std::isnan(value) ? tr("-") : tr("%1 mm").arg(static_cast<qint64>(value));
        parts << QStringLiteral("%1 %2").arg(model::SensorHistory::seriesName(series), shown);
    }
    return tr("%1 s: %2").arg(*at, 0, 'f', 3).arg(parts.join(QStringLiteral(", ")));
}

std::vector<QPolygonF> SensorPlot::lines(int series, TimeRange range, int widthPx) const
{
    const auto &points = history_.series(series);
    std::vector<QPolygonF> lines(1);
    // One point before and after the range, so lines reach the edges.
    auto begin = firstAtOrAfter(points, range.from);
    if (begin != points.begin()) {
        --begin;
    }
    auto end = firstAtOrAfter(points, range.to);
    if (end != points.end()) {
        ++end;
    }
    if (frozen_) {
        const auto newest = std::upper_bound(points.begin(), points.end(), frozenDataEnd_,
                                             [](double t, const QPointF &point) { return t < point.x(); });
        end = std::min(end, newest);
        begin = std::min(begin, end);
    }
    const auto count = end - begin;
    const int buckets = std::max(1, widthPx);
    // The last point drawn: no line is drawn from it across an outage.
    std::optional<double> lastX;
    const auto breakAtOutage = [&](double x) {
        if (lastX && history_.outageBetween(*lastX, x)) {
            breakLine(lines);
        }
    };
    if (count <= 2 * buckets) {
        for (auto it = begin; it != end; ++it) {
            if (std::isnan(it->y())) {
                breakLine(lines);
            } else {
                breakAtOutage(it->x());
                lines.back() << *it;
                lastX = it->x();
            }
        }
    } else {
        // Many points per pixel: the minimum and maximum of each pixel column
        // draw the same picture as all of them. The history's block extremes
        // give them without walking every point.
        const double secondsPerBucket = range.span() / buckets;
        auto it = begin;
        while (it != end) {
            const double bucketEnd = range.from + (std::floor((it->x() - range.from) / secondsPerBucket) + 1) * secondsPerBucket;
            auto bucketStop = firstAtOrAfter(it, end, bucketEnd);
            if (bucketStop == it) {
                ++bucketStop; // a rounding that put the column's end at its first point
            }
            const auto extremes = history_.extremes(series, indexOf(points, it), indexOf(points, bucketStop));
            it = bucketStop;
            if (extremes.low) {
                const QPointF &low = points[*extremes.low];
                const QPointF &high = points[*extremes.high];
                const bool lowFirst = low.x() <= high.x();
                breakAtOutage(std::min(low.x(), high.x()));
                lines.back() << (lowFirst ? low : high) << (lowFirst ? high : low);
                lastX = std::max(low.x(), high.x());
            }
            if (extremes.gap) {
                breakLine(lines);
            }
        }
    }
    if (lines.back().isEmpty()) {
        lines.pop_back();
    }
    return lines;
}

bool SensorPlot::exportCsv(const QString &path, QString *error) const
{
    QFile file(path);
    const TimeRange range = viewRange();
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text) ||
        file.write(history_.csv(range.from, range.to).toUtf8()) < 0) {
        if (error) {
            *error = tr("cannot write %1: %2").arg(path, file.errorString());
        }
        return false;
    }
    return true;
}

bool SensorPlot::exportPng(const QString &path, QString *error)
{
    if (!exportImage().save(path, "PNG")) {
        if (error) {
            *error = tr("cannot write the image %1").arg(path);
        }
        return false;
    }
    return true;
}

QRectF SensorPlot::plotArea() const { return plotAreaFor(size()); }

QRectF SensorPlot::plotAreaFor(QSize size) const
{
    const TimeRange range = viewRange();
    return areaInside(size, maximumIn(range, false), maximumIn(range, true));
}

// Room for the widest value label on each side and a line of text above
// (the units) and below (the times), in the widget's font: a larger font
// gets wider margins instead of labels cut at the edge.
SensorPlot::Margins SensorPlot::marginsFor(double irMax, double drivenMax) const
{
    const QFontMetricsF metrics(font());
    const auto widest = [&metrics](double maximum) {
        // Every label is a whole number no longer than the top one.
        return std::max(metrics.horizontalAdvance(QStringLiteral("8888")),
                        metrics.horizontalAdvance(QString::number(maximum, 'f', 0)));
    };
    const double side = kTickLength + kLabelGap;
    return {std::ceil(widest(irMax) + side), std::ceil(widest(drivenMax) + side),
            std::ceil(metrics.height() * 1.75), std::ceil(metrics.height() + kTickLength + 2)};
}

QRectF SensorPlot::areaInside(QSize size, double irMax, double drivenMax) const
{
    const Margins margins = marginsFor(irMax, drivenMax);
    return QRectF(margins.left, margins.top, std::max(1.0, size.width() - margins.left - margins.right),
                  std::max(1.0, size.height() - margins.top - margins.bottom));
}

QSize SensorPlot::minimumSizeHint() const
{
    // The three texts over the plot side by side, and room for two or three
    // value ticks (a laptop's dock with a larger font, a replay's controls
    // above).
    const QFontMetrics metrics(font());
    const Margins margins = marginsFor(0, 0);
    const int titles = metrics.horizontalAdvance(tr("IR mm")) + metrics.horizontalAdvance(tr("paused")) +
                       metrics.horizontalAdvance(tr("driven mm")) + 4 * static_cast<int>(kLabelGap);
    return QSize(std::max(titles, static_cast<int>(margins.left + margins.right) + 8 * metrics.averageCharWidth()),
                 static_cast<int>(margins.top + margins.bottom + 2.5 * metrics.height()));
}

// The time step whose labels, at their widest, stand apart across `width`.
double SensorPlot::timeStepFor(TimeRange range, double width) const
{
    const QFontMetricsF metrics(font());
    const auto widestLabel = [&](double step) {
        double widest = 0;
        for (double t : ticksIn(range.from, range.to, step)) {
            widest = std::max(widest, metrics.horizontalAdvance(timeTickLabel(t, step)));
        }
        return widest + 2 * kLabelGap;
    };
    double step = niceStep(range.span(), std::max(2, static_cast<int>(width / 90)));
    // Wider labels (a larger font, "10:30" against "5 s") take a coarser
    // step; a few rounds settle it (a step's labels are never wider than
    // those of a finer one by much).
    for (int round = 0; round < 4; ++round) {
        const int fitting = std::max(1, static_cast<int>(width / widestLabel(step)));
        const double coarser = niceStep(range.span(), fitting);
        if (coarser <= step) {
            break;
        }
        step = coarser;
    }
    return step;
}

int SensorPlot::valueTicksFor(const QRectF &area) const
{
    return std::max(2, static_cast<int>(area.height() / (2.5 * QFontMetricsF(font()).height())));
}

std::vector<SensorPlot::AxisLabel> SensorPlot::axisLabels(QSize size) const
{
    const QFontMetricsF metrics(font());
    const TimeRange range = viewRange();
    const double irMax = maximumIn(range, false);
    const double drivenMax = maximumIn(range, true);
    const QRectF area = areaInside(size, irMax, drivenMax);
    const double height = metrics.height();
    std::vector<AxisLabel> labels;
    // A label `text` whose box is its own size, at x (placed by
    // `alignment`: the x is its left, centre or right) and top y; left out
    // where it would touch one placed before (the units first, then the
    // values, then the times: a time under the lowest value gives way).
    const auto add = [&](double x, double top, Qt::Alignment alignment, const QString &text) {
        const double width = metrics.horizontalAdvance(text);
        const double left = alignment & Qt::AlignRight ? x - width : alignment & Qt::AlignHCenter ? x - width / 2 : x;
        const QRectF box(left, top, width, height);
        const QRectF apart = box.adjusted(-kLabelGap / 2, 0, kLabelGap / 2, 0);
        if (std::none_of(labels.begin(), labels.end(), [&apart](const AxisLabel &placed) {
                return placed.box.intersects(apart);
            })) {
            labels.push_back({box, text});
        }
    };
    const double titleTop = area.top() - 1.5 * height;
    add(2, titleTop, Qt::AlignLeft, tr("IR mm"));
    add(size.width() - 2, titleTop, Qt::AlignRight, tr("driven mm"));
    if (isFrozen() && !exporting_) {
        add(size.width() / 2.0, titleTop, Qt::AlignHCenter, tr("paused"));
    }
    const int valueTicks = valueTicksFor(area);
    for (double mm : ticksIn(0, irMax, niceStep(irMax, valueTicks))) {
        const double y = area.bottom() - mm / irMax * area.height();
        add(area.left() - kTickLength - 2, y - height / 2, Qt::AlignRight, QString::number(mm, 'f', 0));
    }
    // The driven distance has its own scale, labelled on the right.
    for (double mm : ticksIn(0, drivenMax, niceStep(drivenMax, valueTicks))) {
        const double y = area.bottom() - mm / drivenMax * area.height();
        add(area.right() + kTickLength + 2, y - height / 2, Qt::AlignLeft, QString::number(mm, 'f', 0));
    }
    const double timeStep = timeStepFor(range, area.width());
    for (double t : ticksIn(range.from, range.to, timeStep)) {
        const double x = area.left() + (t - range.from) / range.span() * area.width();
        add(x, area.bottom() + kTickLength, Qt::AlignHCenter, timeTickLabel(t, timeStep));
    }
    return labels;
}

double SensorPlot::secondsAtX(double x) const
{
    const QRectF area = plotArea();
    const TimeRange range = viewRange();
    return range.from + (x - area.left()) / area.width() * range.span();
}

double SensorPlot::maximumIn(TimeRange range, bool driven) const
{
    double maximum = 0;
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        if ((series == model::SensorHistory::kDrivenSeries) != driven || !isSeriesVisible(series)) {
            continue;
        }
        const auto &points = history_.series(series);
        const double to = frozen_ ? std::min(range.to, frozenDataEnd_) : range.to;
        const auto first = firstAtOrAfter(points, range.from);
        const auto last = std::upper_bound(first, points.end(), to,
                                           [](double t, const QPointF &point) { return t < point.x(); });
        // The largest magnitude is that of the lowest or of the highest value.
        const auto extremes = history_.extremes(series, indexOf(points, first), indexOf(points, last));
        if (extremes.low) {
            maximum = std::max({maximum, std::abs(points[*extremes.low].y()), std::abs(points[*extremes.high].y())});
        }
        // The distance driven holds its last value while the robot stands
        // still: the value from before the range is drawn across it.
        if (driven && first != points.begin() && !std::isnan(std::prev(first)->y())) {
            maximum = std::max(maximum, std::abs(std::prev(first)->y()));
        }
    }
    // A round top for the axis, never zero, with room above the highest
    // value so that its line never runs on the frame.
    const double step = maximum > 1000 ? 1000 : 100;
    return std::max(step, std::ceil(maximum * kAxisHeadroom / step) * step);
}

void SensorPlot::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    paintPlot(painter, size());
}

void SensorPlot::paintPlot(QPainter &painter, QSize size)
{
    painter.fillRect(QRect(QPoint(), size), palette().base());
    const TimeRange range = viewRange();
    const double irMax = maximumIn(range, false);
    const double drivenMax = maximumIn(range, true);
    const QRectF area = areaInside(size, irMax, drivenMax);
    drawAxes(painter, size, area, range, irMax, drivenMax);
    painter.setClipRect(area);
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        if (isSeriesVisible(series)) {
            drawSeries(painter, area, range, series, series == model::SensorHistory::kDrivenSeries ? drivenMax : irMax);
        }
    }
    painter.setClipping(false);
    if (!exporting_) {
        drawCursor(painter, area);
    }
}

void SensorPlot::drawSeries(QPainter &painter, const QRectF &area, TimeRange range, int series, double yMax) const
{
    const double xScale = area.width() / range.span();
    const double yScale = area.height() / yMax;
    painter.setPen(QPen(seriesColor(series, palette()), 1)); // 1 px: the fast path of the raster engine
    std::vector<QPolygonF> runs = lines(series, range, static_cast<int>(area.width()));
    if (series == model::SensorHistory::kDrivenSeries) {
        holdLastValue(runs, range);
    }
    for (const QPolygonF &line : runs) {
        QPolygonF onScreen;
        onScreen.reserve(line.size());
        for (const QPointF &point : line) {
            onScreen << QPointF(area.left() + (point.x() - range.from) * xScale, area.bottom() - point.y() * yScale);
        }
        if (onScreen.size() == 1) {
            painter.drawPoint(onScreen.front());
        } else {
            painter.drawPolyline(onScreen);
        }
    }
}

// The distance driven is a running total: between two odometry messages
// (a robot standing still sends none) it keeps its last value, drawn on up
// to the newest data shown.
void SensorPlot::holdLastValue(std::vector<QPolygonF> &runs, TimeRange range) const
{
    if (runs.empty() || runs.back().isEmpty()) {
        return;
    }
    const QPointF last = runs.back().back();
    const double dataEnd = std::min(range.to, frozen_ ? frozenDataEnd_ : history_.lastTime());
    if (last.x() < dataEnd && !history_.outageBetween(last.x(), dataEnd)) {
        runs.back() << QPointF(dataEnd, last.y());
    }
}

void SensorPlot::drawAxes(QPainter &painter, QSize size, const QRectF &area, TimeRange range, double irMax,
                          double drivenMax) const
{
    const QColor text = palette().text().color();
    // A light grid: the frame's colour, half seen, under the lines. Mixed
    // into the background beforehand and filled as one-pixel rectangles: an
    // opaque rectangle is one memory fill, where a translucent line is a
    // span per row that the raster engine hands to its thread pool once a
    // line is taller than about a hundred pixels (a wake-up per grid line
    // and repaint, more than the drawing itself).
    const QColor grid = mixedColour(palette().base().color(), palette().mid().color(), 0.45);
    painter.setPen(text);
    for (double t : ticksIn(range.from, range.to, timeStepFor(range, area.width()))) {
        const double x = area.left() + (t - range.from) / range.span() * area.width();
        painter.fillRect(QRectF(std::floor(x), area.top(), 1, area.height()).toRect(), grid);
        painter.drawLine(QPointF(x, area.bottom()), QPointF(x, area.bottom() + kTickLength));
    }
    const int valueTicks = valueTicksFor(area);
    for (double mm : ticksIn(0, irMax, niceStep(irMax, valueTicks))) {
        const double y = area.bottom() - mm / irMax * area.height();
        painter.fillRect(QRectF(area.left(), std::floor(y), area.width(), 1).toRect(), grid);
        painter.drawLine(QPointF(area.left() - kTickLength, y), QPointF(area.left(), y));
    }
    for (double mm : ticksIn(0, drivenMax, niceStep(drivenMax, valueTicks))) {
        const double y = area.bottom() - mm / drivenMax * area.height();
        painter.drawLine(QPointF(area.right(), y), QPointF(area.right() + kTickLength, y));
    }
    painter.setPen(palette().mid().color());
    painter.drawRect(area);
    painter.setPen(text);
    for (const AxisLabel &label : axisLabels(size)) {
        labels_.draw(painter, label.box, Qt::AlignHCenter | Qt::AlignTop, label.text);
    }
}

std::vector<SensorPlot::LegendEntry> SensorPlot::legendLayout(double width) const
{
    const QFontMetrics metrics(font());
    const double rowHeight = metrics.height() + 6;
    std::vector<LegendEntry> entries;
    const double indent = marginsFor(0, 0).left;
    double x = indent;
    double y = 4;
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        if (!isSeriesVisible(series)) {
            continue;
        }
        const double entryWidth = 22 + metrics.horizontalAdvance(model::SensorHistory::seriesName(series)) + 4;
        // A new row where the entry would run past the right edge.
        if (x > indent && x + entryWidth > width - 4) {
            x = indent;
            y += rowHeight;
        }
        entries.push_back({series, QRectF(x, y, entryWidth, rowHeight)});
        x += entryWidth + 12;
    }
    return entries;
}

void SensorPlot::drawLegend(QPainter &painter, const QRectF &box) const
{
    for (const LegendEntry &entry : legendLayout(box.width())) {
        const QRectF place = entry.place.translated(box.topLeft());
        const double y = place.center().y();
        painter.setPen(QPen(seriesColor(entry.series, palette()), 2));
        painter.drawLine(QPointF(place.left(), y), QPointF(place.left() + 18, y));
        painter.setPen(palette().text().color());
        painter.drawText(place.adjusted(22, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter,
                         model::SensorHistory::seriesName(entry.series));
    }
}

QSize SensorPlot::exportPlotSize() { return QSize(kExportWidth, kExportHeight); }

QImage SensorPlot::exportImage()
{
    const QSize plotSize = exportPlotSize();
    const std::vector<LegendEntry> legend = legendLayout(plotSize.width());
    const int legendHeight = legend.empty() ? 0 : static_cast<int>(std::ceil(legend.back().place.bottom())) + 6;
    QImage image(plotSize + QSize(0, legendHeight), QImage::Format_RGB32);
    image.fill(palette().base().color());
    exporting_ = true; // no "paused" and no cursor in the picture
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::TextAntialiasing);
        paintPlot(painter, plotSize);
        drawLegend(painter, QRectF(0, plotSize.height(), plotSize.width(), legendHeight));
    }
    exporting_ = false;
    return image;
}

// The cursor is a dashed line only: its values are the readout
// (readoutChanged), shown beside the plot, never over the data.
void SensorPlot::drawCursor(QPainter &painter, const QRectF &area) const
{
    if (!cursorX_ || *cursorX_ < area.left() || *cursorX_ > area.right()) {
        return;
    }
    painter.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
    painter.drawLine(QPointF(*cursorX_, area.top()), QPointF(*cursorX_, area.bottom()));
}

void SensorPlot::wheelEvent(QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / kWheelNotch;
    if (notches != 0) {
        zoom(std::pow(kWheelZoomPerNotch, notches), secondsAtX(event->position().x()));
    }
    event->accept();
}

void SensorPlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        dragStartX_ = event->position().x();
    }
}

void SensorPlot::mouseMoveEvent(QMouseEvent *event)
{
    const double x = event->position().x();
    if (dragStartX_ && (event->buttons() & Qt::LeftButton)) {
        const double seconds = (*dragStartX_ - x) / plotArea().width() * viewRange().span();
        dragStartX_ = x;
        pan(seconds);
    }
    setCursorX(x);
}

void SensorPlot::mouseReleaseEvent(QMouseEvent *) { dragStartX_.reset(); }

void SensorPlot::leaveEvent(QEvent *) { setCursorX(std::nullopt); }

} // namespace ronny::widgets
