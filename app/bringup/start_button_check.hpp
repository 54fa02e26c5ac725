// The mode switch and the start button (docs/bring-up.md fact 1), seen
// changing: the person puts the switch on manual, then on autonomous
// without touching the button, then presses the button. The switch is
// right when the control unit reports each position (0x32, 0x31). The
// button's level is right when no mission starts while the button is left
// alone and one starts at the press; a mission that starts by itself
// within kStartQuietUs of the switch means the unit reads the idle button
// as held: start_pressed_level is the other way round.
#ifndef RONNY_BRINGUP_START_BUTTON_CHECK_HPP
#define RONNY_BRINGUP_START_BUTTON_CHECK_HPP

#include <cstdint>

#include "bringup/step_outcome.hpp"

namespace ronny::bringup {

constexpr uint64_t kStartQuietUs = 2'000'000;

class StartButtonCheck {
public:
    enum class Stage { SwitchToManual, SwitchToAutonomous, HandsOff, PressStart, Done };

    explicit StartButtonCheck(int currentStartPressedLevel) : currentLevel_(currentStartPressedLevel) {}

    void onManualMode();
    void onAutonomousMode(uint64_t timeUs);
    // A 0x37 report: a phase other than idle and manual is a mission under way.
    void onMissionPhase(int phase, uint64_t timeUs);
    // The clock, for the hands-off window.
    void onTime(uint64_t timeUs);

    Stage stage() const { return stage_; }
    // Passed once Done; failed before.
    StepOutcome outcome() const;

private:
    int currentLevel_;
    Stage stage_ = Stage::SwitchToManual;
    uint64_t autonomousAtUs_ = 0;
    bool startedByItself_ = false;
};

} // namespace ronny::bringup

#endif
