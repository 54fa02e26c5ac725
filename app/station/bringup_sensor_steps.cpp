#include "station/bringup_sensor_steps.hpp"

#include "bringup/tape_threshold.hpp"
#include "session/command_frames.hpp"

namespace ronny::station {

using bringup::CalUnit;

namespace {

QString sensorTitle(int sensor)
{
    switch (sensor) {
    case RONNY_IR_LEFT_REAR:
        return BringupStep::tr("left rear");
    case RONNY_IR_LEFT_FRONT:
        return BringupStep::tr("left front");
    case RONNY_IR_RIGHT_FRONT:
        return BringupStep::tr("right front");
    case RONNY_IR_RIGHT_REAR:
        return BringupStep::tr("right rear");
    default:
        return BringupStep::tr("front");
    }
}

QString readingsText(const std::optional<bringup::IrReadings> &readings)
{
    if (!readings)
        return BringupStep::tr("No IR readings from the robot yet.");
    QStringList parts;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const uint16_t mm = (*readings)[sensor];
        const QString value = mm == RONNY_IR_ABOVE_RANGE ? BringupStep::tr("far")
                              : mm == RONNY_IR_BELOW_RANGE ? BringupStep::tr("near")
                                                           : BringupStep::tr("%1 mm").arg(mm);
        parts << QStringLiteral("%1: %2").arg(sensorTitle(sensor), value);
    }
    return parts.join(QStringLiteral(", "));
}

} // namespace

IrIdentityStep::IrIdentityStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Which IR sensor is which"), BringupScene::CoverSensor, context, parent),
      start_(addButton(tr("Start"))), covered_(addButton(tr("Covered")))
{
    instructions()->setText(tr("Stand the robot with nothing within 30 cm of its sensors and press Start."));
    covered_->setEnabled(false);
    connect(start_, &QPushButton::clicked, this, [this] {
        baseline_ = context_.tally.irReadings();
        if (!baseline_)
            return conclude(bringup::StepOutcome::fail(tr("no IR readings from the robot yet").toStdString()));
        clearOutcome();
        identification_ = bringup::IrIdentification();
        next_ = 0;
        covered_->setEnabled(true);
        showSensorToCover();
    });
    connect(covered_, &QPushButton::clicked, this, [this] {
        const auto now = context_.tally.irReadings();
        std::string why;
        const auto seen = now ? bringup::changedSensor(*baseline_, *now, &why) : std::nullopt;
        if (!seen) {
            result()->setText(tr("<b>Not seen:</b> %1. Cover the sensor again.")
                                  .arg(QString::fromStdString(why).toHtmlEscaped()));
            return;
        }
        identification_.record(static_cast<ronny_ir_sensor>(next_), *seen);
        result()->clear();
        if (++next_ < RONNY_IR_COUNT)
            return showSensorToCover();
        covered_->setEnabled(false);
        picture()->setSensor(std::nullopt);
        conclude(identification_.outcome(
            context_.inUseValue(CalUnit::Sensor, RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3)));
    });
}

void IrIdentityStep::showSensorToCover()
{
    picture()->setSensor(static_cast<ronny_ir_sensor>(next_));
    instructions()->setText(tr("Hold a hand about 10 cm in front of the <b>%1</b> sensor (marked red), press "
                               "Covered, then take the hand away.")
                                .arg(sensorTitle(next_)));
}

void IrIdentityStep::refresh()
{
    liveFigures()->setText(readingsText(context_.tally.irReadings()));
}

IrWallStep::IrWallStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("IR sensors against a wall"), BringupScene::Wall, context, parent),
      read_(addButton(tr("Read")))
{
    connect(read_, &QPushButton::clicked, this, &IrWallStep::takeReading);
    showPosition();
}

void IrWallStep::showPosition()
{
    const auto sensor = static_cast<ronny_ir_sensor>(sensor_);
    const bringup::WallDistances at = bringup::wallDistancesFor(sensor);
    picture()->setSensor(sensor);
    instructions()->setText(tr("Hold a flat board square to the <b>%1</b> sensor, %2 mm from it (measure from the "
                               "sensor's face), and press Read.")
                                .arg(sensorTitle(sensor_))
                                .arg(far_ ? at.farMm : at.nearMm));
}

void IrWallStep::takeReading()
{
    const auto readings = context_.tally.irReadings();
    if (!readings)
        return conclude(bringup::StepOutcome::fail(tr("no IR readings from the robot yet").toStdString()));
    if (sensor_ == 0 && !far_) {
        clearOutcome();
        combined_ = bringup::StepOutcome::pass("");
    }
    const int mm = (*readings)[sensor_];
    if (!far_) {
        nearMm_ = mm;
        far_ = true;
        return showPosition();
    }
    far_ = false;
    const auto sensor = static_cast<ronny_ir_sensor>(sensor_);
    const bringup::StepOutcome one =
        bringup::irWallFitOutcome(sensor, nearMm_, mm, bringup::irCorrectionOf(context_.inUse, sensor));
    if (!one.passed) {
        sensor_ = 0;
        showPosition();
        return conclude(one);
    }
    combined_.reason += (combined_.reason.empty() ? "" : "; ") + one.reason;
    combined_.fields.insert(combined_.fields.end(), one.fields.begin(), one.fields.end());
    if (++sensor_ < RONNY_IR_COUNT)
        return showPosition();
    sensor_ = 0;
    showPosition();
    conclude(combined_);
}

void IrWallStep::refresh()
{
    liveFigures()->setText(readingsText(context_.tally.irReadings()));
}

TapeStep::TapeStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Tape"), BringupScene::Tape, context, parent),
      tape_(addButton(tr("Tape under the sensor: calibrate"))), floor_(addButton(tr("On the floor: calibrate")))
{
    instructions()->setText(tr("Hold the black tape under the reflectance sensor and press the first button; then "
                               "put the robot on the white floor and press the second. The threshold is set "
                               "halfway between the two readings."));
    floor_->setEnabled(false);
    connect(tape_, &QPushButton::clicked, this, [this] {
        clearOutcome();
        await(Awaiting::Tape);
    });
    connect(floor_, &QPushButton::clicked, this, [this] { await(Awaiting::Floor); });
    unanswered_.setSingleShot(true);
    connect(&unanswered_, &QTimer::timeout, this, [this] {
        awaiting_ = Awaiting::Nothing;
        floor_->setEnabled(false);
        conclude(bringup::StepOutcome::fail(
            tr("the sensor unit did not answer calibrate_tape_sensor with its reading").toStdString()));
    });
}

void TapeStep::await(Awaiting what)
{
    if (!send(session::calibrateTapeSensorFrame()))
        return;
    awaiting_ = what;
    unanswered_.start(kAnswerMs);
}

void TapeStep::onMessage(const ronny::Message &message, uint64_t, bool sent)
{
    if (sent || ronny::idOf(message) != RONNY_MSG_TAPE_REFERENCE || awaiting_ == Awaiting::Nothing)
        return;
    const int reading = ronny::as<RONNY_MSG_TAPE_REFERENCE>(message).value;
    unanswered_.stop();
    if (awaiting_ == Awaiting::Tape) {
        tapeReading_ = reading;
        floor_->setEnabled(true);
    } else {
        conclude(bringup::tapeThresholdOutcome(tapeReading_.value_or(reading), reading));
        floor_->setEnabled(false);
    }
    awaiting_ = Awaiting::Nothing;
}

void TapeStep::refresh()
{
    const auto latest = context_.tally.tapeReference();
    liveFigures()->setText(latest ? tr("Latest reading of the tape sensor: %1 of 255").arg(*latest)
                                  : tr("No reading of the tape sensor yet."));
}

} // namespace ronny::station
