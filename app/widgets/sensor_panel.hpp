// The robot's sensors in words and numbers: the drawing with the five IR
// distances, the distance driven (net and odometer), the heading, the tape
// sensor, the reported mode and the communication unit's bus health.
#ifndef RONNY_WIDGETS_SENSOR_PANEL_HPP
#define RONNY_WIDGETS_SENSOR_PANEL_HPP

#include <QLabel>
#include <QWidget>

#include "model/link_health.hpp"
#include "model/map_model.hpp"
#include "model/robot_state.hpp"
#include "widgets/robot_drawing.hpp"

namespace ronny::widgets {

class SensorPanel : public QWidget {
    Q_OBJECT
public:
    explicit SensorPanel(const model::RobotState &state, QWidget *parent = nullptr);

    // Draws the values as stale (greyed, with their age) whenever the link
    // is not live.
    void followHealth(const model::LinkHealth &health);
    // "Not current: the link is lost; the last message came 3.2 s ago."
    // Empty while the values are current.
    QString staleText() const { return stale_->isHidden() ? QString() : stale_->text(); }
    bool showsStale() const { return !stale_->isHidden(); }
    // Shows the heading of the map's pose estimate.
    void followPose(const model::MapModel &map);

    RobotDrawing *drawing() const { return drawing_; }
    QString distanceDrivenText() const { return distance_->text(); }
    QString tapeFoundText() const { return tapeFound_->text(); }
    QString tapeReferenceText() const { return tapeReference_->text(); }
    QString modeText() const { return mode_->text(); }
    QString odometerText() const { return odometer_->text(); }
    QString busHealthText() const { return busHealth_->text(); }
    // "90° (west)": counter-clockwise from the map's north, as odometry turns.
    QString headingText() const { return heading_->text(); }

private:
    void refresh();
    void showHealth(const model::LinkHealth &health);
    void showPose(const model::MapModel &map);

    const model::RobotState &state_;
    QLabel *stale_;
    QWidget *facts_;
    RobotDrawing *drawing_;
    QLabel *distance_;
    QLabel *tapeFound_;
    QLabel *tapeReference_;
    QLabel *mode_;
    QLabel *odometer_;
    QLabel *heading_;
    QLabel *busHealth_;
};

} // namespace ronny::widgets

#endif
