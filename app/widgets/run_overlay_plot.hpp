// Runs side by side: the regulator's error (top) and one IR sensor's
// distance (below) of two or more runs on one time axis, seconds since each
// run's start button, each run in a colour of its own. The error is drawn
// thin where the regulator had no usable side or the robot was not on a
// straight, and thick on the scored straights; out-of-range readings are
// gaps. Long runs are drawn from each pixel column's extremes.
#ifndef RONNY_WIDGETS_RUN_OVERLAY_PLOT_HPP
#define RONNY_WIDGETS_RUN_OVERLAY_PLOT_HPP

#include <QColor>
#include <QImage>
#include <QList>
#include <QWidget>
#include <memory>

#include "runscore/run_trace.hpp"

namespace ronny::widgets {

struct OverlayRun {
    QString label;  // the legend's text
    QColor colour;
    std::shared_ptr<const runscore::RunTrace> trace;
};

class RunOverlayPlot : public QWidget {
    Q_OBJECT
public:
    explicit RunOverlayPlot(QWidget *parent = nullptr);

    void setRuns(QList<OverlayRun> runs);
    const QList<OverlayRun> &runs() const { return runs_; }
    // The IR sensor drawn below (0x40 order); left front by default.
    void setSensor(int sensor);
    int sensor() const { return sensor_; }

    // Seconds since the start of the earliest and latest reading of all runs.
    double fromSeconds() const { return from_; }
    double toSeconds() const { return to_; }
    // The plot with the legend under it (what Save PNG writes).
    QImage exportImage();

    QSize sizeHint() const override { return {900, 480}; }
    QSize minimumSizeHint() const override { return {320, 220}; }

    // As many runs as have colours of their own (the sensor plot's).
    static constexpr int kMaxRuns = 6;
    // The colour of run `index`: the sensor plot's series colours, readable
    // on light and dark themes and distinct from each other.
    static QColor runColour(int index, const QPalette &palette);

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct Pane {
        QRectF area;
        double low = 0;
        double high = 1;
        QString title;
    };
    void paintPlot(QPainter &painter, const QRect &bounds) const;
    void drawPane(QPainter &painter, const Pane &pane, bool errorPane) const;
    void drawTimeAxis(QPainter &painter, const QRectF &area) const;
    void drawLegend(QPainter &painter, const QRectF &box) const;
    double xOf(const QRectF &area, double seconds) const;
    int legendHeight() const;

    QList<OverlayRun> runs_;
    int sensor_ = RONNY_IR_LEFT_FRONT;
    double from_ = 0;
    double to_ = 1;
    double errorLimit_ = 20; // mm either side
    double irHigh_ = 300;
};

} // namespace ronny::widgets

#endif
