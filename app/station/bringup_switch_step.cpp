#include "station/bringup_switch_step.hpp"

namespace ronny::station {

using Stage = bringup::StartButtonCheck::Stage;

StartButtonStep::StartButtonStep(BringupContext &context, QWidget *parent)
    : BringupStep(tr("Start button and mode switch"), BringupScene::Switch, context, parent),
      start_(addButton(tr("Start")))
{
    instructions()->setText(tr("Put the robot on a stand with its wheels free and press Start."));
    connect(start_, &QPushButton::clicked, this, [this] {
        clearOutcome();
        check_.emplace(context_.inUseValue(bringup::CalUnit::Control, RONNY_CONTROL_CAL_START_PRESSED_LEVEL));
        // A switch already on manual is not reported again.
        if (context_.tally.autonomous() == false)
            check_->onManualMode();
        showStage();
    });
}

void StartButtonStep::onMessage(const ronny::Message &message, uint64_t timeUs, bool sent)
{
    if (!check_ || sent)
        return;
    switch (ronny::idOf(message)) {
    case RONNY_MSG_MANUAL_MODE:
        check_->onManualMode();
        break;
    case RONNY_MSG_AUTONOMOUS_MODE:
        check_->onAutonomousMode(timeUs);
        break;
    case RONNY_MSG_MISSION_PHASE:
        check_->onMissionPhase(ronny::as<RONNY_MSG_MISSION_PHASE>(message).phase, timeUs);
        break;
    default:
        break;
    }
    check_->onTime(timeUs);
}

void StartButtonStep::showStage()
{
    switch (check_->stage()) {
    case Stage::SwitchToManual:
        instructions()->setText(tr("Put the mode switch on <b>manual</b>."));
        break;
    case Stage::SwitchToAutonomous:
        instructions()->setText(tr("Put the mode switch on <b>autonomous</b>. Do not touch the start button."));
        break;
    case Stage::HandsOff:
        instructions()->setText(tr("Wait: do not touch the start button."));
        break;
    case Stage::PressStart:
        instructions()->setText(tr("Press the <b>start button</b>."));
        break;
    case Stage::Done:
        instructions()->setText(tr("Put the mode switch back on <b>manual</b>."));
        break;
    }
}

void StartButtonStep::refresh()
{
    if (!check_)
        return;
    check_->onTime(context_.tally.lastTimeUs());
    showStage();
    const auto autonomous = context_.tally.autonomous();
    liveFigures()->setText(!autonomous ? tr("The switch has not been reported yet.")
                           : *autonomous ? tr("The robot reports: autonomous.")
                                         : tr("The robot reports: manual."));
    if (check_->stage() == Stage::Done && !outcome())
        conclude(check_->outcome());
}

} // namespace ronny::station
