#include "widgets/tuning_panel.hpp"

#include <QFormLayout>
#include <QVBoxLayout>

#include "link/command_frames.hpp"

namespace ronny::widgets {

TuningPanel::TuningPanel(const TuningValues &initial, QWidget *parent)
    : QWidget(parent), kp_(new TuningField(parseGain, initial.kp, this)),
      kd_(new TuningField(parseGain, initial.kd, this)),
      trim_(new TuningField(parseMotorTrim, initial.trim, this)),
      calibrate_(new QPushButton(tr("Calibrate tape sensor"), this)), sent_(initial)
{
    calibrate_->setToolTip(tr("Place the robot on the floor (not on tape), then press."));
    auto *form = new QFormLayout;
    form->addRow(tr("KP gain:"), kp_);
    form->addRow(tr("KD gain:"), kd_);
    form->addRow(tr("Motor trim:"), trim_);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(calibrate_, 0, Qt::AlignLeft);
    layout->addStretch(1);

    connect(kp_, &TuningField::valueAccepted, this, [this](int byte, const QString &text) {
        sent_.kp = text;
        emit frameReady(link::setKpFrame(static_cast<uint8_t>(byte)));
        emit valuesSent(sent_);
    });
    connect(kd_, &TuningField::valueAccepted, this, [this](int byte, const QString &text) {
        sent_.kd = text;
        emit frameReady(link::setKdFrame(static_cast<uint8_t>(byte)));
        emit valuesSent(sent_);
    });
    connect(trim_, &TuningField::valueAccepted, this, [this](int trim, const QString &text) {
        sent_.trim = text;
        emit frameReady(link::setMotorTrimFrame(static_cast<int8_t>(trim)));
        emit valuesSent(sent_);
    });
    connect(calibrate_, &QPushButton::clicked, this, [this] { emit frameReady(link::calibrateTapeSensorFrame()); });
}

void TuningPanel::setSendingEnabled(bool enabled)
{
    kp_->sendButton()->setEnabled(enabled);
    kd_->sendButton()->setEnabled(enabled);
    trim_->sendButton()->setEnabled(enabled);
    calibrate_->setEnabled(enabled);
}

} // namespace ronny::widgets
