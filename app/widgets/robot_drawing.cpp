#include "widgets/robot_drawing.hpp"

#include <QPainter>
#include <algorithm>
#include <array>

#include "model/ir_sensors.hpp"

namespace ronny::widgets {

namespace {
// Where each sensor sits on the round body, as a unit vector from the centre
// (x right, y down), and on which side of it its text goes.
struct SensorPlace {
    QPointF direction;
    Qt::Alignment textSide;
};
const std::array<SensorPlace, RONNY_IR_COUNT> kPlaces = {{
    {{-1.0, 0.45}, Qt::AlignRight},   // left rear
    {{-1.0, -0.45}, Qt::AlignRight},  // left front
    {{1.0, -0.45}, Qt::AlignLeft},    // right front
    {{1.0, 0.45}, Qt::AlignLeft},     // right rear
    {{0.0, -1.0}, Qt::AlignHCenter},  // front
}};
} // namespace

RobotDrawing::RobotDrawing(const model::RobotState &state, QWidget *parent) : QWidget(parent), state_(state)
{
    connect(&state_, &model::RobotState::changed, this, [this] {
        if (state_.distances() != requested_) {
            requested_ = state_.distances();
            throttle_.request();
        }
    });
}

QString RobotDrawing::distanceText(int sensor) const
{
    const auto distances = state_.distances();
    if (!distances) {
        return tr("no reading yet");
    }
    return model::formatIrReading(sensor, (*distances)[static_cast<size_t>(sensor)]);
}

void RobotDrawing::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QFontMetrics metrics(font());
    const QPointF centre(width() / 2.0, height() / 2.0 + metrics.height());
    const double radius = std::max(20.0, std::min(width() / 5.0, height() / 2.0 - 2.5 * metrics.height()));

    painter.setPen(QPen(palette().windowText(), 2));
    painter.setBrush(palette().button());
    painter.drawEllipse(centre, radius, radius);
    // The front, so it is clear which way the drawing faces.
    painter.drawLine(centre, centre + QPointF(0, -radius * 0.6));

    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const SensorPlace &place = kPlaces[static_cast<size_t>(sensor)];
        QPointF unit = place.direction / std::hypot(place.direction.x(), place.direction.y());
        const QPointF onBody = centre + unit * radius;
        painter.setBrush(palette().highlight());
        painter.drawRect(QRectF(onBody - QPointF(4, 4), QSizeF(8, 8)));

        // "above range (> 304 mm)" goes on two lines so it fits beside the body.
        const QString text = distanceText(sensor).replace(QStringLiteral(" ("), QStringLiteral("\n("));
        const QSize textSize = metrics.size(0, text) + QSize(4, 0);
        QPointF anchor = onBody;
        if (place.textSide == Qt::AlignRight) {
            anchor += QPointF(-10 - textSize.width(), -textSize.height() / 2.0);
        } else if (place.textSide == Qt::AlignLeft) {
            anchor += QPointF(10, -textSize.height() / 2.0);
        } else {
            anchor += QPointF(-textSize.width() / 2.0, -6 - textSize.height());
        }
        // Never outside the widget, however narrow the dock.
        anchor.setX(std::clamp(anchor.x(), 1.0, std::max(1.0, width() - textSize.width() - 1.0)));
        anchor.setY(std::max(anchor.y(), 1.0));
        painter.drawText(QRectF(anchor, QSizeF(textSize)), Qt::AlignCenter, text);
    }
}

} // namespace ronny::widgets
