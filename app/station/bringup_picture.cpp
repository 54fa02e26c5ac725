#include "station/bringup_picture.hpp"

#include <QPainter>
#include <QPainterPath>

namespace ronny::station {

namespace {

// Where each IR sensor sits on the body (fractions of its width and
// height from the top left), and the way it looks (unit vector).
struct SensorSpot {
    QPointF at;
    QPointF looks;
};

SensorSpot sensorSpot(ronny_ir_sensor sensor)
{
    switch (sensor) {
    case RONNY_IR_LEFT_REAR:
        return {{0.0, 0.75}, {-1, 0}};
    case RONNY_IR_LEFT_FRONT:
        return {{0.0, 0.3}, {-1, 0}};
    case RONNY_IR_RIGHT_FRONT:
        return {{1.0, 0.3}, {1, 0}};
    case RONNY_IR_RIGHT_REAR:
        return {{1.0, 0.75}, {1, 0}};
    default:
        return {{0.5, 0.0}, {0, -1}};
    }
}

QPointF onBody(const QRectF &body, QPointF fraction)
{
    return {body.left() + fraction.x() * body.width(), body.top() + fraction.y() * body.height()};
}

void drawArrow(QPainter &painter, const QPainterPath &path)
{
    painter.drawPath(path);
    const QPointF tip = path.pointAtPercent(1.0);
    const qreal angle = path.angleAtPercent(1.0);
    QPainterPath head;
    head.moveTo(tip);
    head.lineTo(tip + QPointF(-10, -5));
    head.lineTo(tip + QPointF(-10, 5));
    head.closeSubpath();
    painter.save();
    painter.translate(tip);
    painter.rotate(-angle);
    painter.translate(-tip);
    painter.fillPath(head, painter.pen().color());
    painter.restore();
}

} // namespace

BringupPicture::BringupPicture(BringupScene scene, QWidget *parent) : QWidget(parent), scene_(scene)
{
    setMinimumSize(180, 180);
}

void BringupPicture::setSensor(std::optional<ronny_ir_sensor> sensor)
{
    sensor_ = sensor;
    update();
}

void BringupPicture::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().base());
    const qreal side = qMin(width(), height());
    const QRectF body(width() / 2.0 - side * 0.18, height() / 2.0 - side * 0.22, side * 0.36, side * 0.44);
    drawSceneProps(painter, body);
    drawRobot(painter, body);
    drawMotion(painter, body);
}

void BringupPicture::drawRobot(QPainter &painter, const QRectF &body) const
{
    painter.setPen(QPen(palette().text().color(), 2));
    painter.setBrush(palette().button());
    painter.drawRoundedRect(body, 6, 6);
    // The claw at the front, the wheels at the sides.
    painter.drawLine(onBody(body, {0.35, 0.0}), onBody(body, {0.35, -0.12}));
    painter.drawLine(onBody(body, {0.65, 0.0}), onBody(body, {0.65, -0.12}));
    painter.setBrush(palette().text());
    painter.drawRect(QRectF(onBody(body, {-0.12, 0.42}), QSizeF(body.width() * 0.1, body.height() * 0.28)));
    painter.drawRect(QRectF(onBody(body, {1.02, 0.42}), QSizeF(body.width() * 0.1, body.height() * 0.28)));
    for (int index = 0; index < RONNY_IR_COUNT; ++index) {
        const auto sensor = static_cast<ronny_ir_sensor>(index);
        const bool marked = sensor_ == sensor;
        painter.setBrush(marked ? QColor(Qt::red) : palette().mid().color());
        painter.drawEllipse(onBody(body, sensorSpot(sensor).at), marked ? 7 : 4, marked ? 7 : 4);
    }
    if (scene_ == BringupScene::Tape || scene_ == BringupScene::Transfer) {
        painter.setBrush(QColor(Qt::darkGray));
        painter.drawEllipse(onBody(body, {0.5, 0.15}), 4, 4); // the reflectance sensor
    }
}

void BringupPicture::drawSceneProps(QPainter &painter, const QRectF &body) const
{
    painter.setPen(QPen(palette().text().color(), 2));
    if ((scene_ == BringupScene::CoverSensor || scene_ == BringupScene::Wall) && sensor_) {
        const SensorSpot spot = sensorSpot(*sensor_);
        const qreal reach = scene_ == BringupScene::Wall ? body.width() * 0.9 : body.width() * 0.35;
        const QPointF centre = onBody(body, spot.at) + spot.looks * reach;
        const QPointF across(spot.looks.y(), spot.looks.x());
        painter.setBrush(scene_ == BringupScene::Wall ? palette().dark() : QBrush(QColor(230, 180, 150)));
        QPolygonF board;
        const qreal half = scene_ == BringupScene::Wall ? 40 : 16;
        board << centre + across * half << centre - across * half << centre - across * half + spot.looks * 8
              << centre + across * half + spot.looks * 8;
        painter.drawPolygon(board);
        if (scene_ == BringupScene::Wall) {
            painter.setPen(QPen(palette().text().color(), 1, Qt::DashLine));
            painter.drawLine(onBody(body, spot.at), centre);
        }
    } else if (scene_ == BringupScene::Tape) {
        painter.fillRect(QRectF(0, body.top() + body.height() * 0.1, width(), 8), Qt::black);
    } else if (scene_ == BringupScene::Switch) {
        const QRectF toggle(body.center().x() - 10, body.center().y() - 14, 20, 28);
        painter.setBrush(palette().window());
        painter.drawRect(toggle);
        painter.drawLine(toggle.center(), toggle.center() + QPointF(8, -16));
        painter.setBrush(QColor(Qt::red));
        painter.drawEllipse(onBody(body, {0.5, 0.85}), 8, 8); // the start button
    }
}

void BringupPicture::drawMotion(QPainter &painter, const QRectF &body) const
{
    painter.setPen(QPen(QColor(0, 120, 215), 3));
    painter.setBrush(Qt::NoBrush);
    QPainterPath path;
    switch (scene_) {
    case BringupScene::LeftCurve:
        path.moveTo(onBody(body, {0.5, -0.2}));
        path.quadTo(onBody(body, {0.5, -0.6}), onBody(body, {-0.4, -0.7}));
        break;
    case BringupScene::StraightLine:
    case BringupScene::Coast:
        path.moveTo(onBody(body, {0.5, -0.2}));
        path.lineTo(onBody(body, {0.5, -0.65}));
        break;
    case BringupScene::TurnInPlace:
        path.arcMoveTo(body.adjusted(-20, -20, 20, 20), 30);
        path.arcTo(body.adjusted(-20, -20, 20, 20), 30, 300);
        break;
    default:
        return;
    }
    drawArrow(painter, path);
    if (scene_ == BringupScene::Coast) {
        painter.setPen(QPen(Qt::red, 3));
        painter.drawLine(onBody(body, {0.2, -0.72}), onBody(body, {0.8, -0.72}));
    }
}

} // namespace ronny::station
