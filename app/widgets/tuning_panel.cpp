#include "widgets/tuning_panel.hpp"

#include <QFormLayout>
#include <QVBoxLayout>

#include "session/command_frames.hpp"

namespace ronny::widgets {

namespace {
constexpr model::TuningValue kValues[] = {model::TuningValue::Kp, model::TuningValue::Kd, model::TuningValue::Trim};
} // namespace

TuningPanel::TuningPanel(const TuningValues &initial, QWidget *parent)
    : QWidget(parent), kp_(new TuningField(parseGain, initial.kp, this)),
      kd_(new TuningField(parseGain, initial.kd, this)),
      trim_(new TuningField(parseMotorTrim, initial.trim, this)),
      calibrate_(new QPushButton(tr("Calibrate tape sensor"), this)), gainSets_(new GainSetBar(this)),
      testRunBox_(new QGroupBox(tr("Test run: the regulator's error on each straight"), this)),
      log_(new QPlainTextEdit(this)), sent_(initial)
{
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(model::RegulatorTuning::kMaxLogEntries);
    log_->setPlaceholderText(tr("Tuning log: what was sent and what the robot reported"));
    log_->setMinimumHeight(log_->fontMetrics().lineSpacing() * 4);
    calibrate_->setToolTip(tr("Place the robot on the floor (not on tape), then press."));
    auto *form = new QFormLayout;
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
    form->addRow(tr("KP gain:"), kp_);
    form->addRow(tr("KD gain:"), kd_);
    form->addRow(tr("Motor trim:"), trim_);
    auto *gainBox = new QGroupBox(tr("Gain sets"), this);
    (new QVBoxLayout(gainBox))->addWidget(gainSets_);
    new QVBoxLayout(testRunBox_);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(calibrate_, 0, Qt::AlignLeft);
    layout->addWidget(gainBox);
    layout->addWidget(testRunBox_, 1);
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
    connect(gainSets_, &GainSetBar::loadRequested, this, [this](const GainSet &set) {
        kp_->setTypedValue(set.kp);
        kd_->setTypedValue(set.kd);
        trim_->setTypedValue(set.trim);
    });
    connect(gainSets_, &GainSetBar::sendRequested, this, &TuningPanel::sendGainSet);
    checkTimer_.setSingleShot(true);
    checkTimer_.setInterval(kGainSetCheckMs);
    connect(&checkTimer_, &QTimer::timeout, this, [this] { checkGainSet(true); });
}

TuningField *TuningPanel::field(model::TuningValue value) const
{
    switch (value) {
    case model::TuningValue::Kp: return kp_;
    case model::TuningValue::Kd: return kd_;
    case model::TuningValue::Trim: return trim_;
    }
    return kp_;
}

void TuningPanel::followRobot(const model::RegulatorTuning &tuning)
{
    tuning_ = &tuning;
    connect(&tuning, &model::RegulatorTuning::changed, this, [this] {
        showRobot();
        showLog();
        checkGainSet(false);
    });
    showRobot();
    showLog();
}

void TuningPanel::followTestRun(const model::TestRunScore &score)
{
    delete testRun_;
    testRun_ = new TestRunView(score, testRunBox_);
    testRunBox_->layout()->addWidget(testRun_);
}

void TuningPanel::setGainSetFolder(const QString &directory) { gainSets_->setFolder(directory); }

void TuningPanel::showRobot()
{
    for (const model::TuningValue value : kValues) {
        field(value)->showRobot(tuning_->reported(value), tr("robot: %1").arg(tuning_->describe(value)));
    }
    // What Save keeps: the three the robot reports, once it reported them.
    const auto kp = tuning_->reported(model::TuningValue::Kp);
    const auto kd = tuning_->reported(model::TuningValue::Kd);
    const auto trim = tuning_->reported(model::TuningValue::Trim);
    gainSets_->setRobotValues(kp && kd && trim ? std::optional<GainSet>(GainSet{{}, *kp, *kd, *trim, {}}) : std::nullopt);
}

void TuningPanel::showLog()
{
    const qint64 added = tuning_->loggedCount() - logShown_;
    const QStringList &log = tuning_->log();
    if (added < 0 || added > log.size()) {
        // Cleared, or more new entries than the log keeps: show it afresh.
        log_->setPlainText(log.join(QLatin1Char('\n')));
    } else if (added > 0) {
        log_->appendPlainText(log.mid(log.size() - static_cast<qsizetype>(added)).join(QLatin1Char('\n')));
    }
    logShown_ = tuning_->loggedCount();
}

QString TuningPanel::robotText(model::TuningValue value) const { return field(value)->robotLabel()->text(); }

void TuningPanel::setSendingEnabled(bool enabled)
{
    kp_->sendButton()->setEnabled(enabled);
    kd_->sendButton()->setEnabled(enabled);
    trim_->sendButton()->setEnabled(enabled);
    calibrate_->setEnabled(enabled);
    gainSets_->setSendingEnabled(enabled);
}

void TuningPanel::setReplay(bool replay)
{
    for (const model::TuningValue value : kValues) {
        field(value)->setReplay(replay);
    }
    if (replay) {
        checking_.reset();
        checkTimer_.stop();
    }
}

// The three values, then one request for the robot's report: the check
// waits for a report that holds all three.
void TuningPanel::sendGainSet(const GainSet &set)
{
    kp_->setTypedValue(set.kp);
    kd_->setTypedValue(set.kd);
    trim_->setTypedValue(set.trim);
    const auto kpByte = session::gainByte(set.kp);
    const auto kdByte = session::gainByte(set.kd);
    if (!kpByte || !kdByte) {
        return; // a set's gains were checked when it was read
    }
    emit frameReady(session::setKpFrame(*kpByte));
    emit frameReady(session::setKdFrame(*kdByte));
    emit frameReady(session::setMotorTrimFrame(static_cast<int8_t>(set.trim)));
    emit frameReady(session::requestRegulatorSettingsFrame());
    sent_ = TuningValues{QString::number(set.kp), QString::number(set.kd), QString::number(set.trim)};
    emit valuesSent(sent_);
    checking_ = set;
    checkTimer_.start();
    gainSets_->setStatus(tr("Sent \"%1\" (%2); waiting for the robot's report...").arg(set.name, set.values()));
}

void TuningPanel::checkGainSet(bool timedOut)
{
    if (!checking_ || !tuning_) {
        return;
    }
    const GainSet &set = *checking_;
    const auto kp = tuning_->reported(model::TuningValue::Kp);
    const auto kd = tuning_->reported(model::TuningValue::Kd);
    const auto trim = tuning_->reported(model::TuningValue::Trim);
    const bool awaiting = tuning_->awaitingConfirmation(model::TuningValue::Kp) ||
                          tuning_->awaitingConfirmation(model::TuningValue::Kd) ||
                          tuning_->awaitingConfirmation(model::TuningValue::Trim);
    if (!awaiting && kp == set.kp && kd == set.kd && trim == set.trim) {
        gainSets_->setStatus(tr("The robot runs \"%1\": %2 (read back).").arg(set.name, set.values()));
    } else if (timedOut) {
        if (!kp || !kd || !trim) {
            gainSets_->setStatus(tr("\"%1\" not confirmed: no report from the robot within %2 s.")
                                     .arg(set.name).arg(kGainSetCheckMs / 1000), true);
        } else {
            GainSet reported{set.name, *kp, *kd, *trim, {}};
            gainSets_->setStatus(tr("\"%1\" not confirmed: the robot reports %2, not %3.")
                                     .arg(set.name, reported.values(), set.values()), true);
        }
    } else {
        return; // not yet
    }
    checking_.reset();
    checkTimer_.stop();
}

} // namespace ronny::widgets
