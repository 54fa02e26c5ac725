#include "widgets/sensor_plot_panel.hpp"

#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace ronny::widgets {

SensorPlotPanel::SensorPlotPanel(model::SensorHistory &history, QWidget *parent)
    : QWidget(parent), history_(history), plot_(new SensorPlot(history, this)),
      pause_(new QPushButton(tr("Pause"), this)), buffer_(new QComboBox(this)),
      readout_(new SummaryLabel(2, this)), message_(new QLabel(this))
{
    const std::pair<QString, double> lengths[] = {
        {tr("keep 1 min"), 60},      {tr("keep 10 min"), 600}, {tr("keep 30 min"), 1800},
        {tr("keep 2 h"), 7200},      {tr("keep the whole session"), model::SensorHistory::kWholeSession}};
    for (const auto &[text, seconds] : lengths) {
        buffer_->addItem(text, seconds);
        if (seconds == history_.bufferSeconds()) {
            buffer_->setCurrentIndex(buffer_->count() - 1);
        }
    }
    buffer_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    buffer_->setMinimumContentsLength(9);
    auto *csv = new QPushButton(tr("CSV..."), this);
    auto *png = new QPushButton(tr("PNG..."), this);
    for (QPushButton *button : {pause_, csv, png}) {
        button->setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Fixed); // no wider than the text
    }
    csv->setToolTip(tr("Export the shown range as CSV"));
    png->setToolTip(tr("Export the plot as a PNG image"));

    // Two short rows rather than one long one: the panel fits a narrow
    // column. The series' toggles come three to a row.
    auto *controls = new QHBoxLayout;
    controls->addWidget(pause_);
    controls->addWidget(buffer_);
    controls->addStretch(1);
    controls->addWidget(csv);
    controls->addWidget(png);
    auto *toggles = new QGridLayout;
    toggles->setContentsMargins(0, 0, 0, 0);
    toggles->setVerticalSpacing(0);
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        auto *toggle = new QCheckBox(model::SensorHistory::seriesName(series), this);
        toggle->setChecked(true);
        connect(toggle, &QCheckBox::toggled, plot_, [this, series](bool on) { plot_->setSeriesVisible(series, on); });
        toggles_[static_cast<std::size_t>(series)] = toggle;
        toggles->addWidget(toggle, series / 3, series % 3);
    }
    colourToggles();
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4); // close together for a laptop's dock
    layout->setSpacing(2);
    layout->addLayout(controls);
    layout->addLayout(toggles);
    layout->addWidget(plot_, 1);
    // Room for the readout always: the plot does not jump as the mouse
    // comes and goes.
    readout_->setMinimumHeight(2 * readout_->fontMetrics().lineSpacing() + 2);
    layout->addWidget(readout_);
    layout->addWidget(message_);
    message_->hide(); // no room kept until an export has something to say
    connect(plot_, &SensorPlot::readoutChanged, readout_, &SummaryLabel::setFullText);

    connect(pause_, &QPushButton::clicked, this, [this] { plot_->isFrozen() ? plot_->follow() : plot_->freeze(); });
    connect(plot_, &SensorPlot::frozenChanged, this,
            [this](bool frozen) { pause_->setText(frozen ? tr("Follow") : tr("Pause")); });
    connect(buffer_, &QComboBox::currentIndexChanged, this,
            [this] { history_.setBufferSeconds(buffer_->currentData().toDouble()); });
    connect(csv, &QPushButton::clicked, this, &SensorPlotPanel::chooseCsvFile);
    connect(png, &QPushButton::clicked, this, &SensorPlotPanel::choosePngFile);
}

void SensorPlotPanel::colourToggles()
{
    for (int series = 0; series < model::SensorHistory::kSeriesCount; ++series) {
        toggles_[static_cast<std::size_t>(series)]->setStyleSheet(
            QStringLiteral("color: %1").arg(seriesColor(series, palette()).name()));
    }
}

void SensorPlotPanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange) {
        colourToggles();
    }
}

void SensorPlotPanel::chooseCsvFile()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the shown range"), QStringLiteral("sensors.csv"),
                                                      tr("CSV files (*.csv)"));
    QString error;
    if (!path.isEmpty()) {
        message_->setText(plot_->exportCsv(path, &error) ? tr("Saved %1").arg(path) : error);
        message_->show();
    }
}

void SensorPlotPanel::choosePngFile()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the plot"), QStringLiteral("sensors.png"),
                                                      tr("PNG images (*.png)"));
    QString error;
    if (!path.isEmpty()) {
        message_->setText(plot_->exportPng(path, &error) ? tr("Saved %1").arg(path) : error);
        message_->show();
    }
}

} // namespace ronny::widgets
