#include "widgets/sensor_panel.hpp"

#include "widgets/heading_text.hpp"

#include <QFormLayout>
#include <QLocale>
#include <QVBoxLayout>
#include <cmath>

namespace ronny::widgets {

namespace {
// For values that change several times a second (the distance driven, the
// heading). A label whose size may change makes the dock lay itself out
// again for every new text, a tenth of the GUI thread's time in a live
// mission; this one keeps a fixed size, and grows only when a text does not
// fit (digits have one width, so about once per added digit). No room is
// kept beyond the text: that would widen the dock past its width on a
// laptop screen and give it a horizontal scroll bar.
void setSteadyText(QLabel *label, const QString &text)
{
    if (label->text() == text) {
        return;
    }
    label->setText(text);
    const QSize needed = label->sizeHint();
    if (needed.width() > label->maximumWidth() || needed.height() != label->maximumHeight()) {
        label->setFixedSize(needed);
    }
}
} // namespace

SensorPanel::SensorPanel(const model::RobotState &state, QWidget *parent)
    : QWidget(parent), state_(state), stale_(new QLabel(this)), facts_(new QWidget(this)),
      drawing_(new RobotDrawing(state, this)),
      distance_(new QLabel(this)), tapeFound_(new QLabel(this)), tapeReference_(new QLabel(this)),
      mode_(new QLabel(this)), odometer_(new QLabel(this)),
      heading_(new QLabel(tr("not known yet"), this)), busHealth_(new QLabel(this))
{
    busHealth_->setWordWrap(true);
    auto *facts = new QFormLayout(facts_);
    facts->setContentsMargins(0, 0, 0, 0);
    facts->addRow(tr("Mode:"), mode_);
    facts->addRow(tr("Distance driven (net):"), distance_);
    facts->addRow(tr("Odometer:"), odometer_);
    facts->addRow(tr("Heading:"), heading_);
    heading_->setToolTip(tr("Degrees counter-clockwise from the map's north, dead-reckoned from odometry"));
    facts->addRow(tr("Tape found:"), tapeFound_);
    facts->addRow(tr("Tape reference:"), tapeReference_);
    facts->addRow(tr("Bus health:"), busHealth_);
    stale_->setWordWrap(true);
    stale_->hide();
    // The drawing takes what the facts leave: its size hint is its
    // minimum, so the panel (in its dock's scroll area, which lays it out
    // at its preferred height for the width) scrolls only where even that
    // does not fit. Rows close together for a laptop's dock.
    facts->setVerticalSpacing(1);
    drawing_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->setSpacing(2);
    layout->addWidget(stale_);
    layout->addWidget(drawing_, 1);
    layout->addWidget(facts_);

    connect(&state_, &model::RobotState::changed, this, &SensorPanel::refresh);
    refresh();
}

void SensorPanel::followHealth(const model::LinkHealth &health)
{
    connect(&health, &model::LinkHealth::changed, this, [this, &health] { showHealth(health); });
    showHealth(health);
}

void SensorPanel::followPose(const model::MapModel &map)
{
    connect(&map, &model::MapModel::changed, this, [this, &map] { showPose(map); });
    showPose(map);
}

void SensorPanel::showPose(const model::MapModel &map)
{
    const auto &pose = map.pose();
    if (!pose) {
        setSteadyText(heading_, tr("not known yet"));
        return;
    }
    if (!pose->headingDeg) {
        setSteadyText(heading_, tr("unknown (the 2015 robot's odometry has no rotation)"));
        return;
    }
    setSteadyText(heading_, widgets::headingText(*pose->headingDeg));
}

void SensorPanel::showHealth(const model::LinkHealth &health)
{
    const bool current = health.isCurrent();
    // Disabled widgets draw with the palette's disabled (grey) colours.
    drawing_->setEnabled(current);
    facts_->setEnabled(current);
    stale_->setVisible(!current);
    if (current) {
        return;
    }
    const QString age = health.ageText();
    const QString why = health.health() == model::Health::Lost ? tr("the link is lost") : tr("the link is quiet");
    stale_->setText(age.isEmpty() ? tr("Not current: %1; no message yet.").arg(why)
                                  : tr("Not current: %1; the last message came %2 ago.").arg(why, age));
}

void SensorPanel::refresh()
{
    const qint64 mm = state_.totalDistanceMm();
    setSteadyText(distance_, tr("%1 mm (%2 m)").arg(mm).arg(QLocale().toString(mm / 1000.0, 'f', 2)));

    const qint64 odometer = state_.odometerMm();
    setSteadyText(odometer_, tr("%1 mm (%2 m)").arg(odometer).arg(QLocale().toString(odometer / 1000.0, 'f', 2)));
    if (const auto bus = state_.busHealth()) {
        busHealth_->setText(tr("%1 lost arbitration, %2 retries, %3 dropped, %4 UART overruns")
                                .arg(bus->arbitrationLost)
                                .arg(bus->retries)
                                .arg(bus->droppedFrames)
                                .arg(bus->uartOverruns));
    } else {
        busHealth_->setText(tr("not reported"));
    }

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
