#include "station/bringup_motion_steps.hpp"

#include "bringup/brake_lead.hpp"
#include "bringup/distance_scale.hpp"
#include "bringup/encoder_crossing.hpp"
#include "bringup/rotation_scale.hpp"

namespace ronny::station {

using bringup::CalUnit;

namespace {

QString odometrySumsText(const bringup::TelemetryTally &tally)
{
    return BringupStep::tr("Since Start: %1 mm driven, %2 rotation units turned (%3 odometry reports)")
        .arg(tally.distanceMm())
        .arg(tally.rotationUnits())
        .arg(tally.odometryRelays());
}

} // namespace

EncoderCrossingStep::EncoderCrossingStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Encoder crossing"), BringupScene::LeftCurve, context, parent),
      start_(addButton(tr("Start"))), drive_(addButton(tr("Drive forward-left 0.5 s"))),
      done_(addButton(tr("Done"))), driver_(context.session)
{
    instructions()->setText(tr("Switch to manual mode. Press Start, then move the robot forward along a left "
                               "curve, by hand or with Forward-left (Q), about 10 cm, and press Done. The "
                               "odometry must count it as forward and as a left turn."));
    connect(start_, &QPushButton::clicked, this, [this] {
        context_.tally.markOdometry();
        clearOutcome();
    });
    connect(drive_, &QPushButton::clicked, this, [this] {
        if (!driver_.start(session::DriveCommand::ForwardLeft, 500))
            showRefusal();
    });
    connect(done_, &QPushButton::clicked, this, [this] {
        conclude(bringup::encoderCrossingOutcome(context_.tally.distanceMm(), context_.tally.rotationUnits(),
                                                 context_.inUseValue(CalUnit::Sensor, RONNY_SENSOR_CAL_ENCODERS_CROSSED)));
    });
}

void EncoderCrossingStep::refresh()
{
    liveFigures()->setText(odometrySumsText(context_.tally));
}

DistanceStep::DistanceStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Distance"), BringupScene::StraightLine, context, parent), start_(addButton(tr("Start"))),
      drive_(addButton(tr("Drive forward 1 s"))), measured_(new QSpinBox(this)), done_(addButton(tr("Done"))),
      driver_(context.session)
{
    instructions()->setText(tr("Mark the floor at the robot's front. Press Start, drive straight ahead in manual "
                               "mode at least 30 cm, measure with a tape measure how far the robot went, enter "
                               "it and press Done."));
    measured_->setRange(0, 10000);
    measured_->setSuffix(tr(" mm"));
    addInput(tr("Tape measure"), measured_);
    connect(start_, &QPushButton::clicked, this, [this] {
        context_.tally.markOdometry();
        clearOutcome();
    });
    connect(drive_, &QPushButton::clicked, this, [this] {
        if (!driver_.start(session::DriveCommand::Forward, 1000))
            showRefusal();
    });
    connect(done_, &QPushButton::clicked, this, [this] {
        conclude(bringup::distanceScaleOutcome(context_.tally.distanceMm(), measured_->value(),
                                               context_.inUseValue(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK)));
    });
}

void DistanceStep::refresh()
{
    liveFigures()->setText(odometrySumsText(context_.tally));
}

RotationStep::RotationStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Rotation"), BringupScene::TurnInPlace, context, parent), start_(addButton(tr("Start"))),
      angle_(new QSpinBox(this)), done_(addButton(tr("Done")))
{
    instructions()->setText(tr("Mark the robot's heading on the floor. Press Start, turn in place in manual mode "
                               "(A or D) two or more full turns until the robot faces the mark again, enter the "
                               "angle turned (360 for each full turn) and press Done."));
    angle_->setRange(0, 3600);
    angle_->setValue(720);
    angle_->setSuffix(tr(" degrees"));
    addInput(tr("Angle turned"), angle_);
    connect(start_, &QPushButton::clicked, this, [this] {
        context_.tally.markOdometry();
        clearOutcome();
    });
    connect(done_, &QPushButton::clicked, this,
            [this] {
                conclude(bringup::rotationScaleOutcome(
                    context_.tally.rotationUnits(), angle_->value(),
                    context_.inUseValue(CalUnit::Sensor, RONNY_SENSOR_CAL_ROTATION_PER_TICK)));
            });
}

void RotationStep::refresh()
{
    liveFigures()->setText(odometrySumsText(context_.tally));
}

CoastStep::CoastStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Coast and brake"), BringupScene::Coast, context, parent),
      run_(addButton(tr("Run the coast test"))), driver_(context.session)
{
    instructions()->setText(tr("Put the robot on the floor in manual mode with at least 1 m free ahead. Run the "
                               "coast test: the station drives forward for one second and brakes; the odometry "
                               "says how far the robot rolls after the stop."));
    connect(run_, &QPushButton::clicked, this, [this] {
        clearOutcome();
        stopping_ = bringup::StoppingDistance();
        runUpOver_ = false;
        roundTripSentUs_.reset();
        measuringRoundTrip_ = send(session::requestMissionPhaseFrame());
        if (measuringRoundTrip_)
            unanswered_.start(kAnswerMs);
    });
    unanswered_.setSingleShot(true);
    connect(&unanswered_, &QTimer::timeout, this, [this] {
        measuringRoundTrip_ = false;
        conclude(bringup::StepOutcome::fail(
            tr("the robot did not answer request_mission_phase: is the link to the control unit up?").toStdString()));
    });
    connect(&driver_, &BringupDrive::stopped, this, [this] { runUpOver_ = true; });
}

void CoastStep::startRunUp()
{
    running_ = driver_.start(session::DriveCommand::Forward, kRunUpMs);
    if (!running_)
        showRefusal();
}

void CoastStep::onMessage(const ronny::Message &message, uint64_t timeUs, bool sent)
{
    const ronny_msg_id id = ronny::idOf(message);
    if (measuringRoundTrip_) {
        if (sent && id == RONNY_MSG_REQUEST_MISSION_PHASE) {
            roundTripSentUs_ = timeUs;
        } else if (!sent && id == RONNY_MSG_MISSION_PHASE && roundTripSentUs_) {
            roundTripUs_ = timeUs - *roundTripSentUs_;
            measuringRoundTrip_ = false;
            unanswered_.stop();
            startRunUp();
        }
        return;
    }
    if (!running_)
        return;
    if (sent && id == RONNY_MSG_STOP && runUpOver_)
        stopping_.onStop(timeUs + roundTripUs_);
    else if (!sent && id == RONNY_MSG_ODOMETRY)
        stopping_.onOdometry(timeUs, ronny::as<RONNY_MSG_ODOMETRY>(message).distance_mm);
    stopping_.onTime(timeUs);
    if (!stopping_.settled())
        return;
    running_ = false;
    const auto stoppingMm = stopping_.stoppingMm();
    if (!stoppingMm)
        return conclude(bringup::StepOutcome::fail(tr("the robot did not drive before the stop").toStdString()));
    const int used = context_.inUseValue(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK);
    const int fresh = context_.found.value(CalUnit::Sensor, RONNY_SENSOR_CAL_DISTANCE_PER_TICK).value_or(used);
    conclude(bringup::brakeLeadOutcome(
        *stoppingMm, context_.inUseValue(CalUnit::Control, RONNY_CONTROL_CAL_BRAKE_MM_PER_100_PWM), used, fresh));
}

void CoastStep::refresh()
{
    if (!running_)
        return;
    liveFigures()->setText(stopping_.stopSent()
                               ? tr("Braking... (the link's round trip: %1 ms)").arg(roundTripUs_ / 1000)
                               : tr("Driving at %1 mm/s").arg(stopping_.speedMmPerS()));
}

} // namespace ronny::station
