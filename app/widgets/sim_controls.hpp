// Controls of the in-process simulated robot: its auto/manual switch, its
// start button and a reset, so both kinds of session run with no hardware.
#ifndef RONNY_WIDGETS_SIM_CONTROLS_HPP
#define RONNY_WIDGETS_SIM_CONTROLS_HPP

#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "model/robot_state.hpp"

namespace ronny::widgets {

class SimControls : public QWidget {
    Q_OBJECT
public:
    explicit SimControls(QWidget *parent = nullptr);

    // Enabled only while the simulated robot is the link.
    void setSimulatorActive(bool active, const QString &mazeName = QString());
    // The firmware's mission state, as the simulated control unit reports it.
    void showMissionState(const QString &state, bool stopped);
    // The mode switch shows what the robot reports (after a reset too),
    // never only what was last chosen here.
    void showReportedMode(model::RobotMode mode);
    QString infoText() const { return info_->text(); }
    QComboBox *modeSwitch() const { return mode_; }
    QPushButton *startButton() const { return start_; }
    QPushButton *resetButton() const { return reset_; }

signals:
    void autonomousSwitchChanged(bool autonomous);
    void startPressed();
    void resetRequested();

private:
    QString mazeName_;
    QLabel *info_;
    QComboBox *mode_;
    QPushButton *start_;
    QPushButton *reset_;
};

} // namespace ronny::widgets

#endif
