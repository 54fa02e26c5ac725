// A top view of the robot (north up, front up) with each IR sensor's distance
// written beside it, as the 2015 program showed them.
#ifndef RONNY_WIDGETS_ROBOT_DRAWING_HPP
#define RONNY_WIDGETS_ROBOT_DRAWING_HPP

#include <QPixmap>
#include <QWidget>
#include <vector>

#include "model/robot_state.hpp"
#include "widgets/label_cache.hpp"
#include "widgets/paint_throttle.hpp"

namespace ronny::widgets {

class RobotDrawing : public QWidget {
    Q_OBJECT
public:
    explicit RobotDrawing(const model::RobotState &state, QWidget *parent = nullptr);

    // The text shown beside a sensor: "123 mm", "below range (< 71 mm)", or
    // "no reading yet".
    QString distanceText(int sensor) const;

    // What the drawing writes and where, at its present size: a text beside
    // each sensor, or, before the first reading, one "no readings yet" above
    // the body. A range text ("above range (> 304 mm)") takes two lines.
    struct Text {
        QRectF box;
        QString text;
    };
    std::vector<Text> texts() const;
    // Where the round body is drawn.
    QRectF bodyRect() const;

    const PaintThrottle &paintThrottle() const { return throttle_; }

    // Its minimum: the panel gives it what is left, the drawing scales to it.
    QSize sizeHint() const override { return minimumSizeHint(); }
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct Geometry {
        QPointF centre;
        double radius;
    };
    Geometry geometry() const;
    // How far above or below the centre a side sensor's mark is, in radii:
    // its direction (1, 0.45) made a unit vector, rounded up.
    static constexpr double kSideMarkOffset = 0.411;
    // What the texts need around the body, in pixels from its centre.
    struct Room {
        struct Term {
            double perRadius = 0;
            double plus = 0;
        };
        // The larger of two terms, each linear in the radius.
        struct Reach {
            Term radii[2];
            double at(double radius) const;
        };
        Reach above;
        Reach below;
        double side = 0;       // beside the body, each side
        double sideTextUp = 0; // a side text above (or below) its mark, at two lines
        double smallestRadius = 0;
    };
    Room roomAround() const;
    // The body and its sensors, which change only with the size, the font,
    // the colours and the enabled state: drawn once into a pixmap.
    const QPixmap &body();

    const model::RobotState &state_;
    // The drawing shows the distances only: the robot state's other changes
    // (odometry many times a second) leave it alone.
    std::optional<model::RobotState::Distances> requested_;
    PaintThrottle throttle_{this};
    QPixmap body_;
    qint64 bodyKey_ = 0; // the palette's cache key the pixmap was drawn with
    bool bodyEnabled_ = true;
    Geometry bodyDrawn_{};
    LabelCache labels_;
    // The widest line a side text can have, measured once per font.
    mutable QFont sideLineFont_;
    mutable double sideLine_ = 0;
};

} // namespace ronny::widgets

#endif
