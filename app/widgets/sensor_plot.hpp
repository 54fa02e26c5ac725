// The sensor history plot: the five IR distances (left axis) and the
// distance driven (right axis) against session time, drawn with QPainter.
//
// The view follows the newest data over a span of seconds until it is
// frozen: by pause, by zooming (mouse wheel) or by panning (drag). A frozen
// view stays put while data keeps arriving; follow() resumes. A cursor under
// the mouse is a dashed line; every series' value at its time is the
// readout, shown beside the plot (never over the data) and new whenever the
// time under the mouse changes (zoom, pan, the view following the data).
// The distance driven keeps its last value while no odometry comes (a
// robot standing still). Out-of-range readings are
// gaps in the lines. Long views are drawn from per-pixel minima and maxima,
// so a whole session draws as fast as a few seconds of it.
#ifndef RONNY_WIDGETS_SENSOR_PLOT_HPP
#define RONNY_WIDGETS_SENSOR_PLOT_HPP

#include <QImage>
#include <QPolygonF>
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "model/sensor_history.hpp"
#include "widgets/label_cache.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::widgets {

struct TimeRange {
    double from = 0;
    double to = 0;
    double span() const { return to - from; }
};

class SensorPlot : public QWidget {
    Q_OBJECT
public:
    static constexpr double kDefaultSpanSeconds = 30;

    explicit SensorPlot(const model::SensorHistory &history, QWidget *parent = nullptr);

    TimeRange viewRange() const;
    bool isFrozen() const { return frozen_.has_value(); }
    // Pause: the view keeps its range and shows only the data there was;
    // zooming and panning a paused view stay paused.
    void freeze();
    void follow();  // the view follows the newest data again
    void setFrozenRange(TimeRange range);
    // Zooms by `factor` (> 1 zooms in) around `atSeconds`; freezes the view.
    void zoom(double factor, double atSeconds);
    // Moves the view by `seconds` (positive: later); freezes the view.
    void pan(double seconds);

    void setSeriesVisible(int series, bool visible);
    bool isSeriesVisible(int series) const { return visible_[static_cast<std::size_t>(series)]; }

    // The cursor at the x where a session time is now (nothing: no cursor).
    // The cursor stays at that x, as under a mouse, when the view changes.
    void setCursorTime(std::optional<double> seconds);
    // The time at the cursor's x in the current view.
    std::optional<double> cursorTime() const;
    // "12.300 s: left rear 140 mm, ..." for the cursor's time.
    QString cursorText() const;

    // The lines of a series in the view for a plot `widthPx` wide, in data
    // coordinates (x seconds, y millimetres): one polygon per unbroken run,
    // so out-of-range readings leave gaps.
    std::vector<QPolygonF> lines(int series, TimeRange range, int widthPx) const;

    // The shown range as CSV (see SensorHistory::csv) and as a PNG image.
    bool exportCsv(const QString &path, QString *error) const;
    bool exportPng(const QString &path, QString *error);
    // What exportPng writes: the plot's view drawn at exportPlotSize()
    // (without the "paused" mark and the cursor) with a legend of the shown
    // series under it, in as many rows as it needs.
    QImage exportImage();
    static QSize exportPlotSize();
    // Where the legend puts each shown series in a box `width` wide.
    struct LegendEntry {
        int series;
        QRectF place;
    };
    std::vector<LegendEntry> legendLayout(double width) const;

    double secondsAtX(double x) const;
    // The top of the IR axis (millimetres) as the current view draws it.
    double irAxisMaximum() const { return maximumIn(viewRange(), false); }
    // The top of the distance driven's axis (millimetres, on the right).
    double drivenAxisMaximum() const { return maximumIn(viewRange(), true); }
    // The plot's rectangle inside the axes, for a widget of `size`: the
    // margins hold the axes' labels in the widget's font.
    QRectF plotAreaFor(QSize size) const;
    // Every text of the axes (ticks, units, "paused") where it is drawn for
    // a widget of `size`: each box is its text's own size, inside the
    // widget and apart from the others.
    struct AxisLabel {
        QRectF box;
        QString text;
    };
    std::vector<AxisLabel> axisLabels(QSize size) const;
    QSize minimumSizeHint() const override;
    // Repaints asked for by new data (at most 30 a second).
    const PaintThrottle &paintThrottle() const { return throttle_; }

signals:
    void frozenChanged(bool frozen);
    // The cursor's readout (cursorText()) changed; empty: no cursor.
    void readoutChanged(const QString &text);

protected:
    void paintEvent(QPaintEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    QRectF plotArea() const;
    void paintPlot(QPainter &painter, QSize size);
    void holdLastValue(std::vector<QPolygonF> &runs, TimeRange range) const;
    void setCursorX(std::optional<double> x);
    void updateReadout();
    double maximumIn(TimeRange range, bool driven) const;
    void drawSeries(QPainter &painter, const QRectF &area, TimeRange range, int series, double yMax) const;
    void drawCursor(QPainter &painter, const QRectF &area) const;
    void drawAxes(QPainter &painter, QSize size, const QRectF &area, TimeRange range, double irMax,
                  double drivenMax) const;
    struct Margins {
        double left, right, top, bottom;
    };
    Margins marginsFor(double irMax, double drivenMax) const;
    QRectF areaInside(QSize size, double irMax, double drivenMax) const;
    double timeStepFor(TimeRange range, double width) const;
    int valueTicksFor(const QRectF &area) const;
    void drawLegend(QPainter &painter, const QRectF &box) const;

    const model::SensorHistory &history_;
    double spanSeconds_ = kDefaultSpanSeconds;
    std::optional<TimeRange> frozen_;
    // While frozen: the newest data time at the moment of freezing; later
    // data is not drawn, so the paused picture stays exactly as it was.
    double frozenDataEnd_ = 0;
    std::array<bool, model::SensorHistory::kSeriesCount> visible_;
    // The cursor's x in the widget (under the mouse).
    std::optional<double> cursorX_;
    QString readout_;
    PaintThrottle throttle_{this};
    std::optional<double> dragStartX_;
    bool exporting_ = false;
    // The axes' labels, laid out once (drawAxes is const: a cache only).
    mutable LabelCache labels_;
};

// The colour of a series on `palette`'s base colour, shared by the plot and
// its toggles: a set for light backgrounds and a set for dark ones, each
// readable (contrast 3:1 or more) and distinct from the others.
QColor seriesColor(int series, const QPalette &palette);

} // namespace ronny::widgets

#endif
