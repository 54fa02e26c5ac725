#include "widgets/tuning_panel.hpp"

#include <QFormLayout>
#include <QVBoxLayout>

#include "session/command_frames.hpp"

namespace ronny::widgets {

TuningPanel::TuningPanel(const TuningValues &initial, QWidget *parent)
    : QWidget(parent), kp_(new TuningField(parseGain, initial.kp, this)),
      kd_(new TuningField(parseGain, initial.kd, this)),
      trim_(new TuningField(parseMotorTrim, initial.trim, this)),
      calibrate_(new QPushButton(tr("Calibrate tape sensor"), this)),
      robot_{new QLabel(this), new QLabel(this), new QLabel(this)}, log_(new QPlainTextEdit(this)), sent_(initial)
{
    for (QLabel *label : robot_) {
        label->setText(tr("robot: unknown"));
    }
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(model::RegulatorTuning::kMaxLogEntries);
    log_->setPlaceholderText(tr("Tuning log: what was sent and what the robot reported"));
    calibrate_->setToolTip(tr("Place the robot on the floor (not on tape), then press."));
    auto *form = new QFormLayout;
    form->addRow(tr("KP gain:"), kp_);
    form->addRow(QString(), robot_[static_cast<std::size_t>(model::TuningValue::Kp)]);
    form->addRow(tr("KD gain:"), kd_);
    form->addRow(QString(), robot_[static_cast<std::size_t>(model::TuningValue::Kd)]);
    form->addRow(tr("Motor trim:"), trim_);
    form->addRow(QString(), robot_[static_cast<std::size_t>(model::TuningValue::Trim)]);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(calibrate_, 0, Qt::AlignLeft);
    layout->addWidget(log_, 1);

    connect(kp_, &TuningField::valueAccepted, this, [this](int byte, const QString &text) {
        sent_.kp = text;
        emit frameReady(session::setKpFrame(static_cast<uint8_t>(byte)));
        emit valuesSent(sent_);
    });
    connect(kd_, &TuningField::valueAccepted, this, [this](int byte, const QString &text) {
        sent_.kd = text;
        emit frameReady(session::setKdFrame(static_cast<uint8_t>(byte)));
        emit valuesSent(sent_);
    });
    connect(trim_, &TuningField::valueAccepted, this, [this](int trim, const QString &text) {
        sent_.trim = text;
        emit frameReady(session::setMotorTrimFrame(static_cast<int8_t>(trim)));
        emit valuesSent(sent_);
    });
    connect(calibrate_, &QPushButton::clicked, this, [this] { emit frameReady(session::calibrateTapeSensorFrame()); });
}

void TuningPanel::followRobot(const model::RegulatorTuning &tuning)
{
    const auto refresh = [this, &tuning] {
        for (int value = 0; value < model::RegulatorTuning::kValueCount; ++value) {
            robot_[static_cast<std::size_t>(value)]->setText(
                tr("robot: %1").arg(tuning.describe(static_cast<model::TuningValue>(value))));
        }
        showLog(tuning);
    };
    connect(&tuning, &model::RegulatorTuning::changed, this, refresh);
    refresh();
}

void TuningPanel::showLog(const model::RegulatorTuning &tuning)
{
    const qint64 added = tuning.loggedCount() - logShown_;
    const QStringList &log = tuning.log();
    if (added < 0 || added > log.size()) {
        // Cleared, or more new entries than the log keeps: show it afresh.
        log_->setPlainText(log.join(QLatin1Char('\n')));
    } else if (added > 0) {
        log_->appendPlainText(log.mid(log.size() - static_cast<qsizetype>(added)).join(QLatin1Char('\n')));
    }
    logShown_ = tuning.loggedCount();
}

QString TuningPanel::robotText(model::TuningValue value) const
{
    return robot_[static_cast<std::size_t>(value)]->text();
}

void TuningPanel::setSendingEnabled(bool enabled)
{
    kp_->sendButton()->setEnabled(enabled);
    kd_->sendButton()->setEnabled(enabled);
    trim_->sendButton()->setEnabled(enabled);
    calibrate_->setEnabled(enabled);
}

} // namespace ronny::widgets
