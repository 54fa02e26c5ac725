#include "widgets/sensor_panel.hpp"

#include <QFormLayout>
#include <QVBoxLayout>

namespace ronny::widgets {

SensorPanel::SensorPanel(const model::RobotState &state, QWidget *parent)
    : QWidget(parent), state_(state), drawing_(new RobotDrawing(state, this)),
      distance_(new QLabel(this)), tapeFound_(new QLabel(this)), tapeReference_(new QLabel(this)),
      mode_(new QLabel(this))
{
    auto *facts = new QFormLayout;
    facts->addRow(tr("Mode:"), mode_);
    facts->addRow(tr("Distance driven:"), distance_);
    facts->addRow(tr("Tape found:"), tapeFound_);
    facts->addRow(tr("Tape reference:"), tapeReference_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(drawing_, 1);
    layout->addLayout(facts);

    connect(&state_, &model::RobotState::changed, this, &SensorPanel::refresh);
    refresh();
}

void SensorPanel::refresh()
{
    const qint64 mm = state_.totalDistanceMm();
    distance_->setText(tr("%1 mm (%2 m)").arg(mm).arg(mm / 1000.0, 0, 'f', 2));

    const int tapes = state_.tapeFoundCount();
    tapeFound_->setText(tapes == 0 ? tr("not yet") : (tapes == 1 ? tr("yes (once)") : tr("yes (%1 times)").arg(tapes)));

    const auto reference = state_.tapeReference();
    tapeReference_->setText(reference ? QString::number(*reference) : tr("not reported yet"));

    switch (state_.mode()) {
    case model::RobotMode::Unknown: mode_->setText(tr("not reported yet")); break;
    case model::RobotMode::Autonomous: mode_->setText(tr("autonomous")); break;
    case model::RobotMode::Manual: mode_->setText(tr("manual")); break;
    }
}

} // namespace ronny::widgets
