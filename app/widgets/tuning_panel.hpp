// Regulator and sensor tuning: KP and KD (gains in steps of 32), motor trim,
// the tape sensor calibration, gain sets, the scored test run and the
// tuning log. Emits the encoded frames to send.
//
// Each field starts from what the robot reports it runs and marks a typed
// value that differs (tuning_field.hpp); in a replay the fields are
// read-only and show the recording's values at the replay's clock. A gain
// set is sent as its three values and one read-back check: the robot's
// next reports must hold all three within kGainSetCheckMs.
#ifndef RONNY_WIDGETS_TUNING_PANEL_HPP
#define RONNY_WIDGETS_TUNING_PANEL_HPP

#include <QGroupBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "model/regulator_tuning.hpp"
#include "model/test_run_score.hpp"
#include "widgets/gain_set.hpp"
#include "widgets/gain_set_bar.hpp"
#include "widgets/test_run_view.hpp"
#include "widgets/tuning_field.hpp"

namespace ronny::widgets {

struct TuningValues {
    QString kp;
    QString kd;
    QString trim;
};

class TuningPanel : public QWidget {
    Q_OBJECT
public:
    // How long the robot has to report a gain set it was sent.
    static constexpr int kGainSetCheckMs = 2000;

    explicit TuningPanel(const TuningValues &initial, QWidget *parent = nullptr);

    TuningField *kpField() const { return kp_; }
    TuningField *kdField() const { return kd_; }
    TuningField *trimField() const { return trim_; }
    QPushButton *calibrateButton() const { return calibrate_; }
    GainSetBar *gainSets() const { return gainSets_; }
    TestRunView *testRun() const { return testRun_; }
    // The values last sent (for the settings).
    TuningValues sentValues() const { return sent_; }

    // Shows what the robot reports in the fields, and the log.
    void followRobot(const model::RegulatorTuning &tuning);
    // Shows the scored test run of the session.
    void followTestRun(const model::TestRunScore &score);
    // Where the gain sets are kept.
    void setGainSetFolder(const QString &directory);
    // "robot: 3200", "robot: unknown (last sent 3232 at 1.200 s)", ...
    QString robotText(model::TuningValue value) const;
    QString logText() const { return log_->toPlainText(); }

    // Whether Send buttons work (no link, a replay: disabled).
    void setSendingEnabled(bool enabled);
    // A replay is shown: the fields are read-only and follow the recording.
    void setReplay(bool replay);

signals:
    void frameReady(const QByteArray &frame);
    void valuesSent(const ronny::widgets::TuningValues &values);

private:
    TuningField *field(model::TuningValue value) const;
    void showRobot();
    void showLog();
    void sendGainSet(const GainSet &set);
    void checkGainSet(bool timedOut);

    TuningField *kp_;
    TuningField *kd_;
    TuningField *trim_;
    QPushButton *calibrate_;
    GainSetBar *gainSets_;
    QGroupBox *testRunBox_;
    TestRunView *testRun_ = nullptr;
    QPlainTextEdit *log_;
    TuningValues sent_;
    const model::RegulatorTuning *tuning_ = nullptr;
    qint64 logShown_ = 0; // the model's loggedCount() the log shows
    std::optional<GainSet> checking_; // sent, not yet confirmed
    QTimer checkTimer_;
};

} // namespace ronny::widgets

#endif
