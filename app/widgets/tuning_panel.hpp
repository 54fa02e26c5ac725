// Regulator and sensor tuning: KP and KD (gains in steps of 32), motor trim,
// and the tape sensor calibration. Emits the encoded frames to send. Beside
// each field: what the robot reports it runs ("sent, not yet confirmed"
// while waiting, "unknown (last sent ...)" without a report), and below,
// the session's tuning log.
#ifndef RONNY_WIDGETS_TUNING_PANEL_HPP
#define RONNY_WIDGETS_TUNING_PANEL_HPP

#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QWidget>

#include "model/regulator_tuning.hpp"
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
    explicit TuningPanel(const TuningValues &initial, QWidget *parent = nullptr);

    TuningField *kpField() const { return kp_; }
    TuningField *kdField() const { return kd_; }
    TuningField *trimField() const { return trim_; }
    QPushButton *calibrateButton() const { return calibrate_; }
    // The values last sent (for the settings).
    TuningValues sentValues() const { return sent_; }

    // Shows what the robot reports, and the log.
    void followRobot(const model::RegulatorTuning &tuning);
    // "robot: 3200", "robot: unknown (last sent 3232 at 1.200 s)", ...
    QString robotText(model::TuningValue value) const;
    QString logText() const { return log_->toPlainText(); }

    // Whether Send buttons work (no link, a replay: disabled).
    void setSendingEnabled(bool enabled);

signals:
    void frameReady(const QByteArray &frame);
    void valuesSent(const ronny::widgets::TuningValues &values);

private:
    void showLog(const model::RegulatorTuning &tuning);

    TuningField *kp_;
    TuningField *kd_;
    TuningField *trim_;
    QPushButton *calibrate_;
    std::array<QLabel *, model::RegulatorTuning::kValueCount> robot_;
    QPlainTextEdit *log_;
    TuningValues sent_;
    qint64 logShown_ = 0; // the model's loggedCount() the log shows
};

} // namespace ronny::widgets

#endif
