// One page of the guided bring-up: a picture of what to do, the
// instructions, what the robot reports right now, the buttons and inputs of
// the step, and its result (passed or failed, and why). The steps
// themselves (bringup_*_steps.cpp) say what they watch and what they
// compute with ronny::bringup; this base lays the page out and keeps the
// result.
#ifndef RONNY_STATION_BRINGUP_STEP_HPP
#define RONNY_STATION_BRINGUP_STEP_HPP

#include <QLabel>
#include <QPushButton>
#include <QWidget>
#include <optional>

#include "bringup/calibration_set.hpp"
#include "bringup/step_outcome.hpp"
#include "bringup/telemetry_tally.hpp"
#include "station/bringup_picture.hpp"

class QFormLayout;
class QHBoxLayout;

namespace ronny::session {
class Session;
}

namespace ronny::station {

// What every step may read and use, owned by the dialog.
struct BringupContext {
    session::Session &session;
    bringup::TelemetryTally &tally;
    // What the robot holds (read when the dialog opened) and what the
    // steps found so far.
    const bringup::CalibrationSet &inUse;
    const bringup::CalibrationSet &found;
    int inUseValue(bringup::CalUnit unit, int field) const { return inUse.valueOrDefault(unit, field); }
};

class BringupStep : public QWidget {
    Q_OBJECT
public:
    BringupStep(const QString &title, BringupScene scene, BringupContext &context, QWidget *parent = nullptr);

    QString title() const { return title_; }
    // The result, once the step concluded (passed or failed).
    const std::optional<bringup::StepOutcome> &outcome() const { return outcome_; }
    bool passed() const { return outcome_ && outcome_->passed; }

    // Every decoded message of the link, after the tally has taken it.
    virtual void onMessage(const ronny::Message &message, uint64_t timeUs, bool sent);
    // After each batch: the live figures.
    virtual void refresh() = 0;

    QLabel *instructions() const { return instructions_; }
    QLabel *liveFigures() const { return live_; }
    QLabel *result() const { return result_; }
    BringupPicture *picture() const { return picture_; }

signals:
    void concluded();

protected:
    // A button of the step's own, in its row of buttons.
    QPushButton *addButton(const QString &text);
    // An input row under the buttons ("Tape measure (mm)").
    void addInput(const QString &label, QWidget *input);
    void conclude(const bringup::StepOutcome &outcome);
    void clearOutcome();
    // Sends a frame through the session; false (and the result says why)
    // when the link does not take it.
    bool send(const QByteArray &frame);
    // The result line says why the robot cannot be driven now.
    void showRefusal();

    BringupContext &context_;

private:
    QString title_;
    BringupPicture *picture_;
    QLabel *instructions_;
    QLabel *live_;
    QLabel *result_;
    QHBoxLayout *buttons_;
    QFormLayout *inputs_;
    std::optional<bringup::StepOutcome> outcome_;
};

} // namespace ronny::station

#endif
