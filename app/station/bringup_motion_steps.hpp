// The bring-up steps that move the robot and read its odometry: the encoder
// crossing, the distance and rotation scales, and the coast test
// (docs/bring-up.md#the-guided-bring-up-what-each-step-computes).
#ifndef RONNY_STATION_BRINGUP_MOTION_STEPS_HPP
#define RONNY_STATION_BRINGUP_MOTION_STEPS_HPP

#include <QSpinBox>
#include <QTimer>

#include "bringup/stopping_distance.hpp"
#include "station/bringup_drive.hpp"
#include "station/bringup_step.hpp"

namespace ronny::station {

class EncoderCrossingStep : public BringupStep {
    Q_OBJECT
public:
    EncoderCrossingStep(BringupContext &context, QWidget *parent = nullptr);
    void refresh() override;

    QPushButton *startButton() const { return start_; }
    QPushButton *driveButton() const { return drive_; }
    QPushButton *doneButton() const { return done_; }

private:
    QPushButton *start_;
    QPushButton *drive_;
    QPushButton *done_;
    BringupDrive driver_;
};

class DistanceStep : public BringupStep {
    Q_OBJECT
public:
    DistanceStep(BringupContext &context, QWidget *parent = nullptr);
    void refresh() override;

    QPushButton *startButton() const { return start_; }
    QPushButton *driveButton() const { return drive_; }
    QSpinBox *measuredBox() const { return measured_; }
    QPushButton *doneButton() const { return done_; }

private:
    QPushButton *start_;
    QPushButton *drive_;
    QSpinBox *measured_;
    QPushButton *done_;
    BringupDrive driver_;
};

class RotationStep : public BringupStep {
    Q_OBJECT
public:
    RotationStep(BringupContext &context, QWidget *parent = nullptr);
    void refresh() override;

    QPushButton *startButton() const { return start_; }
    QSpinBox *angleBox() const { return angle_; }
    QPushButton *doneButton() const { return done_; }

private:
    QPushButton *start_;
    QSpinBox *angle_;
    QPushButton *done_;
};

class CoastStep : public BringupStep {
    Q_OBJECT
public:
    static constexpr int kRunUpMs = 1000;
    // The robot answers request_mission_phase within this, or the test stops.
    static constexpr int kAnswerMs = 2000;

    CoastStep(BringupContext &context, QWidget *parent = nullptr);
    void onMessage(const ronny::Message &message, uint64_t timeUs, bool sent) override;
    void refresh() override;

    QPushButton *runButton() const { return run_; }
    const bringup::StoppingDistance &stopping() const { return stopping_; }

private:
    QPushButton *run_;
    BringupDrive driver_;
    void startRunUp();

    bringup::StoppingDistance stopping_;
    bool running_ = false;
    // The link's round trip, measured first with a request for the mission
    // phase and its answer.
    std::optional<uint64_t> roundTripSentUs_;
    bool measuringRoundTrip_ = false;
    uint64_t roundTripUs_ = 0;
    QTimer unanswered_;
    // The run-up is over: the next stop sent is this step's (the main
    // window sends stops of its own, e.g. when its keyboard loses focus).
    bool runUpOver_ = false;
};

} // namespace ronny::station

#endif
