// The map as the user sees it: the 17x17 window of the 33x33 model. Gray is
// unexplored, white drivable, black wall, red the goal; walls the station saw
// itself with the IR sensors (manual mode) in a colour of their own; the
// path driven in a faint robot colour (map_path_layer.hpp); the robot a blue
// square turned to its estimated heading with an arrow (a disc when the
// heading is unknown), drawn wherever the pose estimate puts it whenever one
// is known, greyed when it is not current (a lost, quiet or closed link, an
// unknown position), with the reason in its tooltip.
#ifndef RONNY_WIDGETS_MAP_VIEW_HPP
#define RONNY_WIDGETS_MAP_VIEW_HPP

#include <QColor>
#include <QWidget>
#include <QLineF>
#include <optional>
#include <vector>

#include "model/ir_sensors.hpp"
#include "model/link_health.hpp"
#include "model/map_model.hpp"
#include "model/robot_state.hpp"
#include "widgets/map_path_layer.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::session {
class Session;
}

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
    QColor seenWall; // a wall the station saw, not one the robot reported
    QColor goal;
    QColor robot;
    QColor staleRobot; // the robot colour, greyed: where it was
    QColor robotArrow;
    QColor path; // a faint robot colour
    QColor irRay;     // the IR readings drawn from the marker
    QColor irTooNear; // a reading below the sensor's range
    QColor grid;
};

class MapView : public QWidget {
    Q_OBJECT
public:
    explicit MapView(const model::MapModel &model, QWidget *parent = nullptr);

    // Greys the robot marker whenever what it shows is not current: the
    // session's link closed, lost or quiet (a replay is current).
    void followSession(const session::Session &session);
    bool showsStaleRobot() const { return !staleReason().isEmpty(); }
    // Why the marker is grey ("the link is closed: ..."); empty when it is not.
    QString staleReason() const;
    // The marker's tooltip: where the robot is, where that came from, and
    // why it is grey if it is. Empty when no pose is known.
    QString markerToolTip() const;
    // Draws the robot's five IR readings as rays from its sensors, placed by
    // the trusted pose (pose::irRay, the mounts of the robot's body), in
    // the map's scale (a square is 400 mm): a reading in range reaches the
    // wall seen (a dot there), one above the range the range's end (dashed,
    // an open ring: nothing within it), one below the range its start (the
    // warning colour, a cross: too near to measure). None while the position
    // or the heading is not known.
    void followSensors(const model::RobotState &robot);
    struct DrawnRay {
        QLineF line; // widget coordinates, from the sensor's face
        model::IrReading reading;
    };
    // The rays as drawn now (empty: none).
    std::vector<DrawnRay> drawnIrRays() const;

    // The widget rectangle of a map cell (empty when outside the window).
    QRectF cellRect(QPoint cell) const;
    // The map cell under a widget position, if any.
    std::optional<QPoint> cellAt(QPointF position) const;

    // Repaints asked for (at most 30 a second; tests and the bench count them).
    const PaintThrottle &paintThrottle() const { return throttle_; }
    const MapPathLayer &pathLayer() const { return pathLayer_; }
    // The widget area the robot marker covers (empty when it is not shown).
    QRect markerRect() const;
    // Where the marker's centre is (nothing when no pose is known).
    std::optional<QPointF> markerCentre() const;

    // Whether the keys drive now (armed by the focus and not refused): a
    // border around the map in the armed colour (palette_colours:
    // armedColour) says so.
    void setDrivingArmed(bool armed);
    bool showsDrivingArmed() const { return drivingArmed_; }
    // The border's width in pixels, along the map's edges.
    static constexpr int kArmedBorder = 4;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    // The map cell under the mouse, or nothing when the mouse left the map.
    void hoveredCellChanged(std::optional<QPoint> cell);

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;

private:
    double cellSize() const;
    QPointF gridTopLeft() const;
    MapPathLayer::Frame pathFrame() const;
    void paintCells(QPainter &painter) const;
    void paintRobot(QPainter &painter) const;
    void paintIrRays(QPainter &painter) const;
    void onSensorsChanged();
    void setHovered(std::optional<QPoint> cell);
    void onModelChanged();
    void onStalenessChanged();

    const model::MapModel &model_;
    const session::Session *session_ = nullptr;
    std::optional<QPoint> hovered_;
    PaintThrottle throttle_{this};
    MapPathLayer pathLayer_;
    quint64 paintedRevision_ = 0;
    quint64 paintedReshapes_ = 0;
    QRect requestedMarker_; // where the marker was when last asked to repaint
    std::optional<double> requestedHeading_; // and which way it pointed
    QString shownStaleReason_;
    bool drivingArmed_ = false;
    const model::RobotState *sensors_ = nullptr;
    QRect requestedRays_; // where the rays were when last asked to repaint
};

} // namespace ronny::widgets

#endif
