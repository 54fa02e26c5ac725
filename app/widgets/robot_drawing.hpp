// A top view of the robot (north up, front up) with each IR sensor's distance
// written beside it, as the 2015 program showed them.
#ifndef RONNY_WIDGETS_ROBOT_DRAWING_HPP
#define RONNY_WIDGETS_ROBOT_DRAWING_HPP

#include <QWidget>

#include "model/robot_state.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::widgets {

class RobotDrawing : public QWidget {
    Q_OBJECT
public:
    explicit RobotDrawing(const model::RobotState &state, QWidget *parent = nullptr);

    // The text shown beside a sensor: "123 mm", "below range (< 71 mm)", or
    // "no reading yet".
    QString distanceText(int sensor) const;

    const PaintThrottle &paintThrottle() const { return throttle_; }

    QSize sizeHint() const override { return QSize(360, 260); }
    QSize minimumSizeHint() const override { return QSize(260, 180); }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    const model::RobotState &state_;
    // The drawing shows the distances only: the robot state's other changes
    // (odometry many times a second) leave it alone.
    std::optional<model::RobotState::Distances> requested_;
    PaintThrottle throttle_{this};
};

} // namespace ronny::widgets

#endif
