// Runs side by side, the window: the sessions picked in the session list
// (two or more, up to RunOverlayPlot::kMaxRuns) read on a thread of their
// own, their error and IR traces overlaid on one time axis aligned at each
// run's start button (run_overlay_plot.hpp), a legend with each run's
// regulator settings and score, a choice of the IR sensor, and Save PNG /
// Save CSV of what it shows. A file that cannot be read is named with the
// reason and left out; the others are still shown.
#ifndef RONNY_WIDGETS_RUN_OVERLAY_HPP
#define RONNY_WIDGETS_RUN_OVERLAY_HPP

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QWidget>

#include "widgets/run_overlay_plot.hpp"

namespace ronny::widgets {

class RunOverlay : public QWidget {
    Q_OBJECT
public:
    explicit RunOverlay(QWidget *parent = nullptr);

    // Reads the recordings and shows them; loaded() follows.
    void showRuns(const QStringList &paths);

    RunOverlayPlot *plot() const { return plot_; }
    QComboBox *sensorChoice() const { return sensor_; }
    QPushButton *savePngButton() const { return savePng_; }
    QPushButton *saveCsvButton() const { return saveCsv_; }
    // The legend's lines, one per run shown, in order.
    QStringList legend() const;
    // What went wrong reading, or what was saved.
    QString message() const { return message_->text(); }

    bool exportPng(const QString &path, QString *error);
    bool exportCsv(const QString &path, QString *error) const;

    // A run's line of the legend: "2026-05-17 09:30:00 · KP 3200, KD 4640,
    // trim 4 · RMS 11.5 mm, peak 30 mm, 0.74 crossings/m over 17.5 m (5 straights)".
    static QString legendText(const QString &name, const runscore::RunTrace &trace);

signals:
    void loaded();

private:
    struct Read;
    void showRead(const QList<Read> &runs);
    void chooseFile(bool png);

    RunOverlayPlot *plot_;
    QComboBox *sensor_;
    QPushButton *savePng_;
    QPushButton *saveCsv_;
    QLabel *legend_;
    QLabel *message_;
    QStringList names_; // the files of the runs shown, in order
    quint64 generation_ = 0;
};

} // namespace ronny::widgets

#endif
