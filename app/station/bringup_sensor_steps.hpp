// The bring-up steps of the sensor unit's sensors: which IR sensor is which,
// each IR sensor against a wall, and the tape sensor
// (docs/bring-up.md#the-guided-bring-up-what-each-step-computes).
#ifndef RONNY_STATION_BRINGUP_SENSOR_STEPS_HPP
#define RONNY_STATION_BRINGUP_SENSOR_STEPS_HPP

#include <QTimer>
#include <array>

#include "bringup/ir_identification.hpp"
#include "bringup/ir_wall_fit.hpp"
#include "station/bringup_step.hpp"

namespace ronny::station {

// Each sensor covered in turn, in 0x40 order.
class IrIdentityStep : public BringupStep {
    Q_OBJECT
public:
    IrIdentityStep(BringupContext &context, QWidget *parent = nullptr);
    void refresh() override;

    QPushButton *startButton() const { return start_; }
    QPushButton *coveredButton() const { return covered_; }

private:
    void showSensorToCover();

    QPushButton *start_;
    QPushButton *covered_;
    std::optional<bringup::IrReadings> baseline_;
    int next_ = 0;
    bringup::IrIdentification identification_;
};

// A board at two distances in front of each sensor in turn.
class IrWallStep : public BringupStep {
    Q_OBJECT
public:
    IrWallStep(BringupContext &context, QWidget *parent = nullptr);
    void refresh() override;

    QPushButton *readButton() const { return read_; }

private:
    void showPosition();
    void takeReading();

    QPushButton *read_;
    int sensor_ = 0;
    bool far_ = false;
    int nearMm_ = 0;
    bringup::StepOutcome combined_;
};

// The tape sensor's reading over the tape, then over the floor.
class TapeStep : public BringupStep {
    Q_OBJECT
public:
    // The sensor unit answers calibrate_tape_sensor within this.
    static constexpr int kAnswerMs = 2000;

    TapeStep(BringupContext &context, QWidget *parent = nullptr);
    void onMessage(const ronny::Message &message, uint64_t timeUs, bool sent) override;
    void refresh() override;

    QPushButton *tapeButton() const { return tape_; }
    QPushButton *floorButton() const { return floor_; }

private:
    enum class Awaiting { Nothing, Tape, Floor };

    QPushButton *tape_;
    QPushButton *floor_;
    void await(Awaiting what);

    Awaiting awaiting_ = Awaiting::Nothing;
    std::optional<int> tapeReading_;
    QTimer unanswered_;
};

} // namespace ronny::station

#endif
