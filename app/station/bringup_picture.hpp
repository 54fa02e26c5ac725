// The picture of what a bring-up step asks the person to do, drawn with
// QPainter: the robot seen from above (the claw at the top), the sensor or
// wheel that matters marked, and the hand, board, tape, path or switch of
// the step.
#ifndef RONNY_STATION_BRINGUP_PICTURE_HPP
#define RONNY_STATION_BRINGUP_PICTURE_HPP

#include <QWidget>
#include <optional>

#include "protocol/ronny_protocol.h"

namespace ronny::station {

enum class BringupScene { CoverSensor, LeftCurve, StraightLine, TurnInPlace, Coast, Wall, Tape, Switch, Transfer };

class BringupPicture : public QWidget {
    Q_OBJECT
public:
    explicit BringupPicture(BringupScene scene, QWidget *parent = nullptr);
    // The sensor the picture marks (covered, or held against the wall).
    void setSensor(std::optional<ronny_ir_sensor> sensor);
    BringupScene scene() const { return scene_; }
    QSize sizeHint() const override { return {220, 220}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    void drawRobot(QPainter &painter, const QRectF &body) const;
    void drawMotion(QPainter &painter, const QRectF &body) const;
    void drawSceneProps(QPainter &painter, const QRectF &body) const;

    BringupScene scene_;
    std::optional<ronny_ir_sensor> sensor_;
};

} // namespace ronny::station

#endif
