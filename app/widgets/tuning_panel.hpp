// Regulator and sensor tuning: KP and KD (gains in steps of 32), motor trim,
// and the tape sensor calibration. Emits the encoded frames to send.
#ifndef RONNY_WIDGETS_TUNING_PANEL_HPP
#define RONNY_WIDGETS_TUNING_PANEL_HPP

#include <QPushButton>
#include <QWidget>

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

    // Whether Send buttons work (no link, a replay: disabled).
    void setSendingEnabled(bool enabled);

signals:
    void frameReady(const QByteArray &frame);
    void valuesSent(const ronny::widgets::TuningValues &values);

private:
    TuningField *kp_;
    TuningField *kd_;
    TuningField *trim_;
    QPushButton *calibrate_;
    TuningValues sent_;
};

} // namespace ronny::widgets

#endif
