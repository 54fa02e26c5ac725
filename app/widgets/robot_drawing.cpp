#include "widgets/robot_drawing.hpp"

#include <QPainter>
#include <QPaintEvent>
#include <algorithm>
#include <array>
#include <cmath>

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
constexpr double kTextGap = 10;     // between a sensor's mark and its text
constexpr double kFrontTextGap = 6; // between the body and the front text

QPointF unitOf(const SensorPlace &place)
{
    return place.direction / std::hypot(place.direction.x(), place.direction.y());
}

// "above range (> 304 mm)" goes on two lines so it fits beside the body.
QStringList linesOf(const QString &text)
{
    const qsizetype split = text.indexOf(QStringLiteral(" ("));
    return split < 0 ? QStringList{text} : QStringList{text.left(split), text.mid(split + 1)};
}

// The widest line a side sensor's text can have: the body leaves room for it.
double widestSideLine(const QFontMetrics &metrics)
{
    double widest = 0;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        if (kPlaces[static_cast<size_t>(sensor)].textSide == Qt::AlignHCenter) {
            continue;
        }
        for (const uint16_t value : {uint16_t{RONNY_IR_BELOW_RANGE}, uint16_t{RONNY_IR_ABOVE_RANGE}, uint16_t{9999}}) {
            for (const QString &line : linesOf(model::formatIrReading(sensor, value))) {
                widest = std::max(widest, static_cast<double>(metrics.horizontalAdvance(line)));
            }
        }
    }
    return widest + 4;
}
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

// The room the texts need around the body, from its centre, for its
// radius: above, the front sensor's text, over the body and over the side
// front texts (which grow upwards from their marks); below, the body and
// the rear sensors' texts (which grow downwards). Side texts are counted
// at two lines, their longest.
RobotDrawing::Room RobotDrawing::roomAround() const
{
    const QFontMetricsF metrics(font());
    if (sideLineFont_ != font() || sideLine_ == 0) {
        sideLineFont_ = font();
        sideLine_ = widestSideLine(QFontMetrics(font()));
    }
    const double twoLines = metrics.height() + metrics.lineSpacing();
    Room room;
    room.sideTextUp = metrics.height() / 2.0 + metrics.lineSpacing();
    room.above = Room::Reach{{{1, kFrontTextGap + twoLines + 1}, {kSideMarkOffset, room.sideTextUp + 2 + twoLines + 1}}};
    room.below = Room::Reach{{{1, 2}, {kSideMarkOffset, room.sideTextUp + 1}}};
    room.side = kTextGap + sideLine_ + 2;
    // The two texts on a side (front and rear) lie apart when their marks
    // are a line apart: 2 * 0.411 r >= one line.
    room.smallestRadius = std::ceil(1.3 * metrics.height());
    return room;
}

double RobotDrawing::Room::Reach::at(double radius) const
{
    return std::max(radii[0].perRadius * radius + radii[0].plus, radii[1].perRadius * radius + radii[1].plus);
}

RobotDrawing::Geometry RobotDrawing::geometry() const
{
    const Room room = roomAround();
    // The largest radius whose texts fit the height: each pair of what
    // reaches up and what reaches down is a bound.
    double byHeight = height();
    for (const Room::Term &up : room.above.radii) {
        for (const Room::Term &down : room.below.radii) {
            byHeight = std::min(byHeight, (height() - up.plus - down.plus) / (up.perRadius + down.perRadius));
        }
    }
    const double radius = std::max(8.0, std::min({width() / 5.0, width() / 2.0 - room.side, byHeight}));
    // What is left over goes half above, half below.
    const double spare = std::max(0.0, height() - room.above.at(radius) - room.below.at(radius));
    return {QPointF(width() / 2.0, room.above.at(radius) + spare / 2.0), radius};
}

// Scales to what it gets: as small as the texts allow at the font, so a
// laptop's dock (or a larger font) never has to scroll for it.
QSize RobotDrawing::minimumSizeHint() const
{
    const Room room = roomAround();
    const double radius = room.smallestRadius;
    const double width = std::max(2 * (room.side + radius), 5 * radius);
    return QSize(static_cast<int>(std::ceil(width)),
                 static_cast<int>(std::ceil(room.above.at(radius) + room.below.at(radius))));
}

QRectF RobotDrawing::bodyRect() const
{
    const Geometry body = geometry();
    return QRectF(body.centre - QPointF(body.radius, body.radius), QSizeF(2 * body.radius, 2 * body.radius));
}

std::vector<RobotDrawing::Text> RobotDrawing::texts() const
{
    const QFontMetrics metrics(font());
    const Geometry body = geometry();
    const Room room = roomAround();
    const auto boxAt = [&](const SensorPlace &place, const QString &text) {
        const QStringList lines = linesOf(text);
        double textWidth = 0;
        for (const QString &line : lines) {
            textWidth = std::max(textWidth, static_cast<double>(metrics.horizontalAdvance(line)) + 4);
        }
        const QSizeF size(textWidth, metrics.height() + (lines.size() - 1) * metrics.lineSpacing());
        const QPointF unit = unitOf(place);
        const QPointF onBody = body.centre + unit * body.radius;
        QPointF anchor = onBody;
        if (place.textSide == Qt::AlignHCenter) {
            // Over the body and over the side front texts, wide as it is.
            const double bottom = std::min(onBody.y() - kFrontTextGap,
                                           body.centre.y() - kSideMarkOffset * body.radius - room.sideTextUp - 2);
            anchor = QPointF(onBody.x() - size.width() / 2.0, bottom - size.height());
        } else {
            anchor.rx() += place.textSide == Qt::AlignRight ? -kTextGap - size.width() : kTextGap;
            // A front sensor's text grows upwards from its mark, a rear one's
            // downwards: the two on a side never meet, however many lines.
            anchor.ry() += unit.y() < 0 ? metrics.height() / 2.0 - size.height() : -metrics.height() / 2.0;
        }
        // Never outside the widget, however narrow the dock.
        anchor.setX(std::clamp(anchor.x(), 1.0, std::max(1.0, width() - size.width() - 1.0)));
        anchor.setY(std::max(anchor.y(), 1.0));
        return Text{QRectF(anchor, size), text};
    };
    if (!state_.distances()) {
        return {boxAt(kPlaces[RONNY_IR_FRONT], tr("no readings yet"))};
    }
    std::vector<Text> shown;
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        shown.push_back(boxAt(kPlaces[static_cast<size_t>(sensor)], distanceText(sensor)));
    }
    return shown;
}

const QPixmap &RobotDrawing::body()
{
    const qreal ratio = devicePixelRatioF();
    const Geometry body = geometry();
    if (body_.size() == size() * ratio && body_.devicePixelRatio() == ratio && bodyKey_ == palette().cacheKey() &&
        bodyEnabled_ == isEnabled() && bodyDrawn_.centre == body.centre && bodyDrawn_.radius == body.radius) {
        return body_;
    }
    body_ = QPixmap(size() * ratio);
    body_.setDevicePixelRatio(ratio);
    body_.fill(Qt::transparent);
    bodyKey_ = palette().cacheKey();
    bodyEnabled_ = isEnabled();
    bodyDrawn_ = body;

    QPainter painter(&body_);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(palette().windowText(), 2));
    painter.setBrush(palette().button());
    painter.drawEllipse(body.centre, body.radius, body.radius);
    // The front, so it is clear which way the drawing faces.
    painter.drawLine(body.centre, body.centre + QPointF(0, -body.radius * 0.6));
    painter.setBrush(palette().highlight());
    for (const SensorPlace &place : kPlaces) {
        const QPointF onBody = body.centre + unitOf(place) * body.radius;
        painter.drawRect(QRectF(onBody - QPointF(4, 4), QSizeF(8, 8)));
    }
    return body_;
}

void RobotDrawing::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    // A repaint for new distances blits the body and draws five short texts:
    // the antialiased body, drawn anew, cost more than all of them.
    painter.drawPixmap(0, 0, body());
    painter.setPen(palette().windowText().color());
    const QFontMetrics metrics(font());
    for (const Text &text : texts()) {
        const QStringList lines = linesOf(text.text);
        for (qsizetype line = 0; line < lines.size(); ++line) {
            const QRectF box(text.box.left(), text.box.top() + static_cast<double>(line) * metrics.lineSpacing(),
                             text.box.width(), metrics.height());
            labels_.draw(painter, box, Qt::AlignHCenter | Qt::AlignTop, lines[line]);
        }
    }
}

} // namespace ronny::widgets
