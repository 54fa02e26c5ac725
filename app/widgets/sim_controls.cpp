#include "widgets/sim_controls.hpp"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace ronny::widgets {

SimControls::SimControls(QWidget *parent)
    : QWidget(parent), info_(new QLabel(this)), mode_(new QComboBox(this)),
      start_(new QPushButton(tr("Press start button"), this)),
      reset_(new QPushButton(tr("Reset robot"), this))
{
    mode_->addItem(tr("autonomous"));
    mode_->addItem(tr("manual"));
    info_->setWordWrap(true);
    start_->setFocusPolicy(Qt::NoFocus);
    reset_->setFocusPolicy(Qt::NoFocus);
    mode_->setFocusPolicy(Qt::NoFocus);

    auto *form = new QFormLayout;
    form->addRow(tr("Mode switch:"), mode_);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(reset_);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(info_);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addStretch(1);

    connect(mode_, &QComboBox::currentIndexChanged, this,
            [this](int index) { emit autonomousSwitchChanged(index == 0); });
    connect(start_, &QPushButton::clicked, this, &SimControls::startPressed);
    connect(reset_, &QPushButton::clicked, this, &SimControls::resetRequested);
    setSimulatorActive(false);
}

void SimControls::showMissionState(const QString &state, bool stopped)
{
    info_->setText(stopped ? tr("Simulated robot in maze %1: mission ended (%2).").arg(mazeName_, state)
                           : tr("Simulated robot in maze %1: mission state %2.").arg(mazeName_, state));
}

void SimControls::showReportedMode(model::RobotMode mode)
{
    if (mode == model::RobotMode::Unknown) {
        return;
    }
    // Showing the robot's state is no request to change it.
    const QSignalBlocker quiet(mode_);
    mode_->setCurrentIndex(mode == model::RobotMode::Autonomous ? 0 : 1);
}

void SimControls::setSimulatorActive(bool active, const QString &mazeName)
{
    mazeName_ = mazeName;
    info_->setText(active ? tr("Simulated robot in maze %1.").arg(mazeName)
                          : tr("Open the simulated robot to use these controls."));
    mode_->setEnabled(active);
    start_->setEnabled(active);
    reset_->setEnabled(active);
}

} // namespace ronny::widgets
