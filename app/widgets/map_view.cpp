#include "widgets/map_view.hpp"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>

#include "pose/ir_sightings.hpp"
#include "session/session.hpp"
#include "widgets/heading_text.hpp"
#include "widgets/palette_colours.hpp"

namespace ronny::widgets {

MapColors::MapColors(const QPalette &palette)
{
    // The map reads like a map on paper in every theme: drivable squares
    // light, walls dark. A light desktop gives its own base and text; on a
    // dark one the map is a dimmed paper, so that white walls in black
    // corridors never invert its meaning.
    const bool dark = isDarkPalette(palette);
    const QColor base = dark ? QColor(0xd2, 0xd2, 0xd2) : palette.color(QPalette::Base);
    const QColor text = dark ? QColor(0x1e, 0x1e, 0x1e) : palette.color(QPalette::Text);
    drivable = base;
    wall = text;
    unexplored = mixedColour(base, text, 0.42);
    grid = mixedColour(base, text, 0.6);
    goal = QColor(0xd0, 0x1e, 0x1e);
    robot = QColor(0x1e, 0x50, 0xe6);
    staleRobot = mixedColour(robot, unexplored, 0.65);
    robotArrow = QColor(0xff, 0xff, 0xff);
    // Half way to the robot's blue: seen at a glance on the drivable squares.
    path = mixedColour(base, robot, 0.5);
    // Magenta: apart from the walls, the path, the marker and the amber of
    // the seen walls (the map is paper-light in every theme).
    irRay = QColor(0xb0, 0x00, 0xb0);
    irTooNear = goal;
    // Amber: a wall, but not one the robot reported.
    seenWall = mixedColour(QColor(0xa0, 0x60, 0x00), text, 0.25);
}

namespace {
constexpr int kWindow = model::MapWindow::kWindowSize;
} // namespace

MapView::MapView(const model::MapModel &model, QWidget *parent) : QWidget(parent), model_(model)
{
    setMouseTracking(true);
    // The map takes the keyboard focus so the driving keys work at once
    // (a focused text field would keep them as text).
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(&model_, &model::MapModel::changed, this, &MapView::onModelChanged);
    paintedRevision_ = model_.dataRevision();
    paintedReshapes_ = model_.path().reshapes();
}

void MapView::onModelChanged()
{
    // Odometry moves only the marker and the end of the path: repaint where
    // the marker was and where it is (the new stretch of path lies between),
    // not the 289 squares.
    // A turn in place leaves the marker's rectangle where it was but turns
    // it: the heading counts as a move (it did not, and the marker kept
    // pointing north until the robot next drove).
    const QRect marker = markerRect();
    const std::optional<double> heading = model_.pose() ? model_.pose()->headingDeg : std::nullopt;
    if (model_.dataRevision() != paintedRevision_ || model_.path().reshapes() != paintedReshapes_) {
        paintedRevision_ = model_.dataRevision();
        paintedReshapes_ = model_.path().reshapes();
        throttle_.request();
    } else if (marker != requestedMarker_ || heading != requestedHeading_) {
        throttle_.request(marker | requestedMarker_);
    }
    requestedMarker_ = marker;
    requestedHeading_ = heading;
    onStalenessChanged(); // an unknown position greys it
}

void MapView::followSession(const session::Session &session)
{
    session_ = &session;
    connect(&session, &session::Session::linkChanged, this, &MapView::onStalenessChanged);
    connect(&session.models().health(), &model::LinkHealth::healthChanged, this, &MapView::onStalenessChanged);
    onStalenessChanged();
}

void MapView::onStalenessChanged()
{
    const QString reason = staleReason();
    if (reason.isEmpty() != shownStaleReason_.isEmpty()) {
        throttle_.request(markerRect());
    }
    shownStaleReason_ = reason;
}

QString MapView::staleReason() const
{
    const auto &pose = model_.pose();
    if (!pose) {
        return {};
    }
    if (session_ && !session_->link()) {
        return tr("the link is closed: this is where the robot was when it closed");
    }
    if (session_) {
        const model::LinkHealth &health = session_->models().health();
        const QString age = health.ageText();
        if (health.health() == model::Health::Lost) {
            return age.isEmpty() ? tr("the link is lost: this is where the robot was")
                                 : tr("the link is lost: this is where the robot was %1 ago").arg(age);
        }
        if (health.health() == model::Health::Quiet) {
            return tr("nothing has come from the robot for %1: this is where it was then").arg(age);
        }
    }
    if (pose->positionSource == pose::PoseSource::Unknown) {
        return tr("its position is not known: it drove in manual mode, and the 2015 robot's odometry says how far "
                  "but not which way; this is where it was last known");
    }
    return {};
}

QString MapView::markerToolTip() const
{
    const auto &pose = model_.pose();
    if (!pose) {
        return {};
    }
    const pose::MapSquare square = pose->square();
    QString text = tr("Robot at x %1 mm, y %2 mm (square %3, %4), heading %5")
                       .arg(std::lround(pose->xMm))
                       .arg(std::lround(pose->yMm))
                       .arg(square.x)
                       .arg(square.y)
                       .arg(pose->headingDeg ? headingText(*pose->headingDeg) : tr("unknown"));
    text += QLatin1Char('\n') + tr("Position from %1, heading from %2")
                                    .arg(QString::fromLatin1(pose::poseSourceName(pose->positionSource)),
                                         QString::fromLatin1(pose::poseSourceName(pose->headingSource)));
    if (const QString reason = staleReason(); !reason.isEmpty()) {
        text += QLatin1Char('\n') + tr("Grey: %1.").arg(reason);
    }
    return text;
}

std::optional<QPointF> MapView::markerCentre() const
{
    const auto &pose = model_.pose();
    if (!pose) {
        return std::nullopt;
    }
    return MapPathLayer::toWidget(pathFrame(), pose->xMm, pose->yMm);
}

QRect MapView::markerRect() const
{
    const auto centre = markerCentre();
    if (!centre) {
        return QRect();
    }
    // A turned square reaches half its diagonal from its centre.
    const double reach = cellSize() * 0.7072 + 2;
    return QRectF(*centre - QPointF(reach, reach), QSizeF(2 * reach, 2 * reach)).toAlignedRect();
}

QSize MapView::sizeHint() const { return QSize(kWindow * 28, kWindow * 28); }
QSize MapView::minimumSizeHint() const { return QSize(kWindow * 12, kWindow * 12); }

double MapView::cellSize() const
{
    return std::floor(std::min(width(), height()) / static_cast<double>(kWindow));
}

QPointF MapView::gridTopLeft() const
{
    const double side = cellSize() * kWindow;
    return QPointF(std::floor((width() - side) / 2), std::floor((height() - side) / 2));
}

MapPathLayer::Frame MapView::pathFrame() const
{
    return {size(), devicePixelRatioF(), gridTopLeft(), cellSize(), model_.window().origin(),
            MapColors(palette()).path};
}

QRectF MapView::cellRect(QPoint cell) const
{
    if (!model_.window().contains(cell)) {
        return QRectF();
    }
    const QPoint origin = model_.window().origin();
    const double size = cellSize();
    // Rows (x) run down the screen, columns (y) to the right: north is up.
    const QPointF topLeft = gridTopLeft() + QPointF((cell.y() - origin.y()) * size,
                                                    (cell.x() - origin.x()) * size);
    return QRectF(topLeft, QSizeF(size, size));
}

std::optional<QPoint> MapView::cellAt(QPointF position) const
{
    const double size = cellSize();
    if (size <= 0) {
        return std::nullopt;
    }
    const QPointF local = position - gridTopLeft();
    const int column = static_cast<int>(std::floor(local.x() / size));
    const int row = static_cast<int>(std::floor(local.y() / size));
    if (row < 0 || row >= kWindow || column < 0 || column >= kWindow) {
        return std::nullopt;
    }
    const QPoint origin = model_.window().origin();
    return QPoint(origin.x() + row, origin.y() + column);
}

void MapView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    // Only the margins around the square grid need the window colour.
    const QRectF grid(gridTopLeft(), QSizeF(cellSize() * kWindow, cellSize() * kWindow));
    const QRegion margins = QRegion(rect()).subtracted(QRegion(grid.toAlignedRect()));
    for (const QRect &margin : margins) {
        painter.fillRect(margin, palette().window());
    }
    paintCells(painter);
    pathLayer_.paint(painter, model_.path(), pathFrame());
    paintRobot(painter);
    // Over the marker: the side sensors' rays to the walls of a corridor
    // lie within the robot's square.
    paintIrRays(painter);
    if (drivingArmed_) {
        paintFrame(painter, rect(), kArmedBorder, armedColour(palette()));
    }
}

void MapView::setDrivingArmed(bool armed)
{
    if (armed != drivingArmed_) {
        drivingArmed_ = armed;
        update();
    }
}

void MapView::paintCells(QPainter &painter) const
{
    // One call per colour and one for all grid lines: a few large calls are
    // much cheaper than 289 small ones.
    QVector<QRectF> unexplored, drivable, walls, seenWalls, goal;
    const QPoint origin = model_.window().origin();
    for (int row = 0; row < kWindow; ++row) {
        for (int column = 0; column < kWindow; ++column) {
            const QPoint cell(origin.x() + row, origin.y() + column);
            const QRectF rect = cellRect(cell);
            if (model_.goal() == cell) {
                goal.append(rect);
                continue;
            }
            switch (model_.cell(cell)) {
            case model::CellState::Unexplored:
                (model_.seenWall(cell) ? seenWalls : unexplored).append(rect);
                break;
            case model::CellState::Drivable: drivable.append(rect); break;
            case model::CellState::Wall: walls.append(rect); break;
            }
        }
    }
    painter.setPen(Qt::NoPen);
    const MapColors colours(palette());
    const std::pair<const QVector<QRectF> *, QColor> layers[] = {{&unexplored, colours.unexplored},
                                                                 {&drivable, colours.drivable},
                                                                 {&walls, colours.wall},
                                                                 {&seenWalls, colours.seenWall},
                                                                 {&goal, colours.goal}};
    for (const auto &[rects, colour] : layers) {
        painter.setBrush(colour);
        painter.drawRects(*rects);
    }

    // Thin grid lines so neighbouring squares of one kind stay countable.
    const QPointF topLeft = gridTopLeft();
    const double side = cellSize() * kWindow;
    QVector<QLineF> grid;
    for (int i = 0; i <= kWindow; ++i) {
        const double offset = i * cellSize();
        grid.append(QLineF(topLeft.x() + offset, topLeft.y(), topLeft.x() + offset, topLeft.y() + side));
        grid.append(QLineF(topLeft.x(), topLeft.y() + offset, topLeft.x() + side, topLeft.y() + offset));
    }
    painter.setPen(QPen(colours.grid, 0));
    painter.drawLines(grid);
}

void MapView::paintRobot(QPainter &painter) const
{
    const auto centre = markerCentre();
    if (!centre) {
        return;
    }
    const auto &pose = model_.pose();
    const double size = cellSize();
    const MapColors colours(palette());
    const QColor body = staleReason().isEmpty() ? colours.robot : colours.staleRobot;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.translate(*centre);
    painter.setPen(Qt::NoPen);
    if (!pose->headingDeg) {
        // Which way it faces is not known: a disc, no arrow.
        painter.setBrush(body);
        painter.drawEllipse(QPointF(0, 0), size * 0.45, size * 0.45);
        painter.restore();
        return;
    }
    // The pose's heading counts counter-clockwise; the painter turns
    // clockwise on screen.
    painter.rotate(-*pose->headingDeg);
    painter.fillRect(QRectF(-size / 2, -size / 2, size, size), body);
    // The heading arrow: a white triangle in the middle half of the square.
    const double half = size / 4;
    QPolygonF arrow;
    arrow << QPointF(0, -half) << QPointF(half * 0.8, half * 0.7) << QPointF(-half * 0.8, half * 0.7);
    painter.setBrush(colours.robotArrow);
    painter.drawPolygon(arrow);
    painter.restore();
}

void MapView::followSensors(const model::RobotState &robot)
{
    sensors_ = &robot;
    connect(&robot, &model::RobotState::changed, this, &MapView::onSensorsChanged);
    connect(&model_, &model::MapModel::changed, this, &MapView::onSensorsChanged);
}

// The rays move with the readings (5 a second) and with the marker: repaint
// where they were and where they are.
void MapView::onSensorsChanged()
{
    QRect rays;
    for (const DrawnRay &ray : drawnIrRays()) {
        rays |= QRectF(ray.line.p1(), ray.line.p2()).normalized().toAlignedRect().adjusted(-6, -6, 6, 6);
    }
    if (rays != requestedRays_) {
        throttle_.request(rays | requestedRays_);
    }
    requestedRays_ = rays;
}

std::vector<MapView::DrawnRay> MapView::drawnIrRays() const
{
    std::vector<DrawnRay> drawn;
    const auto &pose = model_.pose();
    const auto distances = sensors_ ? sensors_->distances() : std::nullopt;
    if (!pose || !pose->headingDeg || pose->positionSource == pose::PoseSource::Unknown || !distances) {
        return drawn;
    }
    const MapPathLayer::Frame frame = pathFrame();
    for (int sensor = 0; sensor < RONNY_IR_COUNT; ++sensor) {
        const uint16_t value = (*distances)[static_cast<std::size_t>(sensor)];
        const model::IrReading reading = model::classifyIrReading(value);
        const model::IrSensorInfo &info = model::irSensorInfo(sensor);
        const double lengthMm = reading == model::IrReading::BelowRange   ? info.minimumMm
                                : reading == model::IrReading::AboveRange ? info.maximumMm
                                                                          : value;
        const pose::IrRay ray = pose::irRay(*pose, sensor);
        drawn.push_back({QLineF(MapPathLayer::toWidget(frame, ray.faceXMm, ray.faceYMm),
                                MapPathLayer::toWidget(frame, ray.faceXMm + ray.dirX * lengthMm,
                                                       ray.faceYMm + ray.dirY * lengthMm)),
                         reading});
    }
    return drawn;
}

void MapView::paintIrRays(QPainter &painter) const
{
    const std::vector<DrawnRay> rays = drawnIrRays();
    if (rays.empty()) {
        return;
    }
    const MapColors colours(palette());
    const bool stale = !staleReason().isEmpty();
    const double width = std::max(1.5, cellSize() / 14);
    const double mark = std::max(3.0, cellSize() / 7);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setClipRect(QRectF(gridTopLeft(), QSizeF(cellSize() * kWindow, cellSize() * kWindow)));
    for (const DrawnRay &ray : rays) {
        const QColor colour = stale ? colours.staleRobot
                              : ray.reading == model::IrReading::BelowRange ? colours.irTooNear
                                                                            : colours.irRay;
        painter.setPen(QPen(colour, width, ray.reading == model::IrReading::AboveRange ? Qt::DashLine : Qt::SolidLine,
                            Qt::FlatCap));
        painter.setBrush(Qt::NoBrush);
        painter.drawLine(ray.line);
        const QPointF end = ray.line.p2();
        const QPointF d(mark / 2, mark / 2);
        switch (ray.reading) {
        case model::IrReading::InRange:
            painter.setPen(Qt::NoPen);
            painter.setBrush(colour);
            painter.drawEllipse(end, mark / 2, mark / 2);
            break;
        case model::IrReading::AboveRange:
            painter.setPen(QPen(colour, width));
            painter.drawEllipse(end, mark / 2, mark / 2);
            break;
        case model::IrReading::BelowRange:
            painter.setPen(QPen(colour, width));
            painter.drawLine(end - d, end + d);
            painter.drawLine(end + QPointF(-d.x(), d.y()), end + QPointF(d.x(), -d.y()));
            break;
        }
    }
    painter.restore();
}

bool MapView::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        if (markerRect().contains(help->pos())) {
            QToolTip::showText(help->globalPos(), markerToolTip(), this, markerRect());
        } else {
            QToolTip::hideText();
            event->ignore();
        }
        return true;
    }
    return QWidget::event(event);
}

void MapView::setHovered(std::optional<QPoint> cell)
{
    if (cell != hovered_) {
        hovered_ = cell;
        emit hoveredCellChanged(cell);
    }
}

void MapView::mouseMoveEvent(QMouseEvent *event) { setHovered(cellAt(event->position())); }

void MapView::leaveEvent(QEvent *) { setHovered(std::nullopt); }

} // namespace ronny::widgets
