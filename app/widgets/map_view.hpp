// The map as the user sees it: the 17x17 window of the 33x33 model. Gray is
// unexplored, white drivable, black wall, red the goal, blue the robot with an
// arrow for its heading, drawn where the pose estimate puts it (turned with
// it); the path driven is drawn faintly on top.
#ifndef RONNY_WIDGETS_MAP_VIEW_HPP
#define RONNY_WIDGETS_MAP_VIEW_HPP

#include <QColor>
#include <QWidget>
#include <optional>
#include <vector>

#include "model/link_health.hpp"
#include "model/ir_sensors.hpp"
#include "model/map_model.hpp"
#include "model/robot_state.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::widgets {

// The map's colours, from the desktop palette so that the map reads as well
// on a dark theme as on a light one: drivable squares in the base colour,
// walls in the text colour, unexplored ones between them; the goal red and
// the robot blue, each shade chosen for the palette's lightness.
struct MapColors {
    explicit MapColors(const QPalette &palette);
    QColor unexplored;
    QColor drivable;
    QColor wall;
    QColor goal;
    QColor robot;
    QColor staleRobot; // the robot colour, greyed: where it was
    QColor robotArrow;
    QColor path; // a faint robot colour
    QColor grid;
    QColor irRay;     // the IR readings drawn from the marker (ir_rays.hpp)
    QColor irTooNear; // a reading below its sensor's range
};

class MapView : public QWidget {
    Q_OBJECT
public:
    explicit MapView(const model::MapModel &model, QWidget *parent = nullptr);

    // Draws the robot marker greyed whenever the link is not live: where it
    // was, not where it is.
    void followHealth(const model::LinkHealth &health);
    bool showsStaleRobot() const { return staleRobot_; }
    // Draws the robot's five IR readings as rays from the marker.
    void followSensors(const model::RobotState &robot);
    // The rays as drawn now, in widget coordinates (empty: none drawn).
    struct DrawnRay {
        QLineF line;
        model::IrReading reading;
    };
    std::vector<DrawnRay> drawnIrRays() const;

    // The widget rectangle of a map cell (empty when outside the window).
    QRectF cellRect(QPoint cell) const;
    // The map cell under a widget position, if any.
    std::optional<QPoint> cellAt(QPointF position) const;

    // Repaints asked for (at most 30 a second; tests and the bench count them).
    const PaintThrottle &paintThrottle() const { return throttle_; }
    // The widget area the robot marker covers (empty when it is not shown).
    QRect markerRect() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    // The map cell under the mouse, or nothing when the mouse left the map.
    void hoveredCellChanged(std::optional<QPoint> cell);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    double cellSize() const;
    QPointF gridTopLeft() const;
    void paintCells(QPainter &painter) const;
    void paintPath(QPainter &painter) const;
    void paintRobot(QPainter &painter) const;
    void paintIrRays(QPainter &painter) const;
    void onSensorsChanged();
    QPointF widgetPoint(QPointF cell) const;
    void setHovered(std::optional<QPoint> cell);
    void onModelChanged();
    std::optional<QPointF> markerCentre() const;

    const model::MapModel &model_;
    std::optional<QPoint> hovered_;
    bool staleRobot_ = false;
    PaintThrottle throttle_{this};
    quint64 paintedRevision_ = 0;
    QRect requestedMarker_; // where the marker was when last asked to repaint
    const model::RobotState *sensors_ = nullptr;
    QRect requestedRays_; // where the rays were when last asked to repaint
};

} // namespace ronny::widgets

#endif
