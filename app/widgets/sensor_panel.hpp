// The robot's sensors in words and numbers: the drawing with the five IR
// distances, the distance driven, the tape sensor and the reported mode.
#ifndef RONNY_WIDGETS_SENSOR_PANEL_HPP
#define RONNY_WIDGETS_SENSOR_PANEL_HPP

#include <QLabel>
#include <QWidget>

#include "model/robot_state.hpp"
#include "widgets/robot_drawing.hpp"

namespace ronny::widgets {

class SensorPanel : public QWidget {
    Q_OBJECT
public:
    explicit SensorPanel(const model::RobotState &state, QWidget *parent = nullptr);

    RobotDrawing *drawing() const { return drawing_; }
    QString distanceDrivenText() const { return distance_->text(); }
    QString tapeFoundText() const { return tapeFound_->text(); }
    QString tapeReferenceText() const { return tapeReference_->text(); }
    QString modeText() const { return mode_->text(); }

private:
    void refresh();

    const model::RobotState &state_;
    RobotDrawing *drawing_;
    QLabel *distance_;
    QLabel *tapeFound_;
    QLabel *tapeReference_;
    QLabel *mode_;
};

} // namespace ronny::widgets

#endif
