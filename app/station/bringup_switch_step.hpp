// The bring-up step of the mode switch and the start button: the person
// moves the switch and presses the button when told; the step watches the
// control unit's reports (bringup::StartButtonCheck).
#ifndef RONNY_STATION_BRINGUP_SWITCH_STEP_HPP
#define RONNY_STATION_BRINGUP_SWITCH_STEP_HPP

#include <optional>

#include "bringup/start_button_check.hpp"
#include "station/bringup_step.hpp"

namespace ronny::station {

class StartButtonStep : public BringupStep {
    Q_OBJECT
public:
    StartButtonStep(BringupContext &context, QWidget *parent = nullptr);
    void onMessage(const ronny::Message &message, uint64_t timeUs, bool sent) override;
    void refresh() override;

    QPushButton *startButton() const { return start_; }

private:
    void showStage();

    QPushButton *start_;
    std::optional<bringup::StartButtonCheck> check_;
};

} // namespace ronny::station

#endif
