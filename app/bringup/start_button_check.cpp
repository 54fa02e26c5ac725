#include "bringup/start_button_check.hpp"

namespace ronny::bringup {

void StartButtonCheck::onManualMode()
{
    if (stage_ != Stage::Done)
        stage_ = Stage::SwitchToAutonomous;
}

void StartButtonCheck::onAutonomousMode(uint64_t timeUs)
{
    if (stage_ == Stage::SwitchToAutonomous) {
        stage_ = Stage::HandsOff;
        autonomousAtUs_ = timeUs;
    }
}

void StartButtonCheck::onMissionPhase(int phase, uint64_t timeUs)
{
    const bool underWay = phase != RONNY_PHASE_IDLE && phase != RONNY_PHASE_MANUAL;
    if (!underWay)
        return;
    if (stage_ == Stage::HandsOff && timeUs < autonomousAtUs_ + kStartQuietUs) {
        startedByItself_ = true;
        stage_ = Stage::Done;
    } else if (stage_ == Stage::PressStart || stage_ == Stage::HandsOff) {
        stage_ = Stage::Done;
    }
}

void StartButtonCheck::onTime(uint64_t timeUs)
{
    if (stage_ == Stage::HandsOff && timeUs >= autonomousAtUs_ + kStartQuietUs)
        stage_ = Stage::PressStart;
}

StepOutcome StartButtonCheck::outcome() const
{
    const FieldRef field{CalUnit::Control, RONNY_CONTROL_CAL_START_PRESSED_LEVEL};
    switch (stage_) {
    case Stage::SwitchToManual:
        return StepOutcome::fail("the control unit has not reported the switch on manual yet");
    case Stage::SwitchToAutonomous:
        return StepOutcome::fail("the control unit has not reported the switch on autonomous yet");
    case Stage::HandsOff:
        return StepOutcome::fail("waiting: the button must stay untouched for a moment");
    case Stage::PressStart:
        return StepOutcome::fail("no mission has started: the button's press has not been seen");
    case Stage::Done:
        break;
    }
    if (startedByItself_) {
        const int level = 1 - currentLevel_;
        return StepOutcome::pass("a mission started without a press: the idle button read as held; "
                                 "start_pressed_level " +
                                     std::to_string(level) + " puts it right",
                                 {{field, level}});
    }
    return StepOutcome::pass("the switch reports both positions and the press starts a mission",
                             {{field, currentLevel_}});
}

} // namespace ronny::bringup
