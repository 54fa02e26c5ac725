// The sensor history plot with its controls: pause/follow, the buffer
// length, a toggle per series, export of the shown range (CSV, PNG), and
// under the plot the cursor's readout: every series' value at the time
// under the mouse, in two lines that are there whether or not the mouse is.
#ifndef RONNY_WIDGETS_SENSOR_PLOT_PANEL_HPP
#define RONNY_WIDGETS_SENSOR_PLOT_PANEL_HPP

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>
#include <array>

#include "model/sensor_history.hpp"
#include "widgets/sensor_plot.hpp"
#include "widgets/summary_label.hpp"

namespace ronny::widgets {

class SensorPlotPanel : public QWidget {
    Q_OBJECT
public:
    SensorPlotPanel(model::SensorHistory &history, QWidget *parent = nullptr);

    SensorPlot *plot() const { return plot_; }
    QPushButton *pauseButton() const { return pause_; }
    QComboBox *bufferBox() const { return buffer_; }
    QCheckBox *seriesToggle(int series) const { return toggles_[static_cast<std::size_t>(series)]; }
    SummaryLabel *readout() const { return readout_; }

protected:
    void changeEvent(QEvent *event) override;

private:
    // Each toggle's text in its series' colour for the current palette.
    void colourToggles();
    void chooseCsvFile();
    void choosePngFile();

    model::SensorHistory &history_;
    SensorPlot *plot_;
    QPushButton *pause_;
    QComboBox *buffer_;
    std::array<QCheckBox *, model::SensorHistory::kSeriesCount> toggles_{};
    SummaryLabel *readout_;
    QLabel *message_;
};

} // namespace ronny::widgets

#endif
