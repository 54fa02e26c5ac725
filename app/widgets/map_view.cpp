#include "widgets/map_view.hpp"

#include "widgets/ir_rays.hpp"
#include "widgets/palette_colours.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QSet>
#include <algorithm>

namespace ronny::widgets {


MapColors::MapColors(const QPalette &palette)
{
    const QColor base = palette.color(QPalette::Base);
    const QColor text = palette.color(QPalette::Text);
    const bool dark = isDarkPalette(palette);
    drivable = base;
    wall = text;
    unexplored = mixedColour(base, text, 0.42);
    grid = mixedColour(base, text, 0.6);
    goal = dark ? QColor(0xff, 0x55, 0x55) : QColor(0xd0, 0x1e, 0x1e);
    robot = dark ? QColor(0x4d, 0x9b, 0xff) : QColor(0x1e, 0x50, 0xe6);
    staleRobot = mixedColour(robot, unexplored, 0.65);
    robotArrow = dark ? QColor(0x10, 0x10, 0x10) : QColor(0xff, 0xff, 0xff);
    path = mixedColour(base, robot, 0.4);
    irRay = dark ? QColor(0xff, 0xb0, 0x40) : QColor(0xe0, 0x70, 0x00);
    irTooNear = goal;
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
}

void MapView::onModelChanged()
{
    // Odometry alone moves only the marker: repaint where it was and where
    // it is, not the 289 squares.
    const QRect marker = markerRect();
    if (model_.dataRevision() != paintedRevision_) {
        paintedRevision_ = model_.dataRevision();
        throttle_.request();
    } else if (marker != requestedMarker_) {
        throttle_.request(marker | requestedMarker_);
    }
    requestedMarker_ = marker;
}

std::optional<QPointF> MapView::markerCentre() const
{
    const auto pose = model_.pose();
    if (!pose || !model_.window().contains(pose->square())) {
        return std::nullopt;
    }
    const QPoint origin = model_.window().origin();
    const double size = cellSize();
    return gridTopLeft() + QPointF((pose->cell.y() - origin.y() + 0.5) * size, (pose->cell.x() - origin.x() + 0.5) * size);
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
    paintPath(painter);
    paintRobot(painter);
    // Over the marker: the side sensors' rays to the walls of a corridor
    // lie within the robot's square.
    paintIrRays(painter);
}

void MapView::paintCells(QPainter &painter) const
{
    // One call per colour and one for all grid lines: a few large calls are
    // much cheaper than 289 small ones.
    QVector<QRectF> unexplored, drivable, walls, goal;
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
            case model::CellState::Unexplored: unexplored.append(rect); break;
            case model::CellState::Drivable: drivable.append(rect); break;
            case model::CellState::Wall: walls.append(rect); break;
            }
        }
    }
    painter.setPen(Qt::NoPen);
    const MapColors colours(palette());
    const std::pair<const QVector<QRectF> *, QColor> layers[] = {
        {&unexplored, colours.unexplored}, {&drivable, colours.drivable}, {&walls, colours.wall}, {&goal, colours.goal}};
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

void MapView::paintPath(QPainter &painter) const
{
    const QVector<QPoint> &path = model_.path();
    if (path.size() < 2) {
        return;
    }
    // Each square-to-square step once, however often it was driven: a long
    // mission stays as cheap to draw as a short one, and one opaque colour
    // keeps overlaps from darkening.
    QSet<QPair<QPoint, QPoint>> steps;
    QVector<QLineF> lines;
    const QPoint origin = model_.window().origin();
    const double size = cellSize();
    const auto centre = [&](QPoint cell) {
        // Cells outside the window give off-grid centres so the line leaves
        // the grid in the right direction; the clip keeps it inside.
        return gridTopLeft() + QPointF((cell.y() - origin.y() + 0.5) * size, (cell.x() - origin.x() + 0.5) * size);
    };
    for (int i = 1; i < path.size(); ++i) {
        const QPoint a = path[i - 1];
        const QPoint b = path[i];
        const auto key = (a.x() < b.x() || (a.x() == b.x() && a.y() < b.y())) ? qMakePair(a, b) : qMakePair(b, a);
        if (!steps.contains(key)) {
            steps.insert(key);
            lines.append(QLineF(centre(a), centre(b)));
        }
    }
    painter.save();
    painter.setClipRect(QRectF(gridTopLeft(), QSizeF(size * kWindow, size * kWindow)));
    painter.setPen(QPen(MapColors(palette()).path, std::max(2.0, size / 6), Qt::SolidLine, Qt::RoundCap));
    painter.drawLines(lines);
    painter.restore();
}

void MapView::paintRobot(QPainter &painter) const
{
    const auto centre = markerCentre();
    if (!centre) {
        return;
    }
    const double size = cellSize();
    const MapColors colours(palette());
    painter.save();
    painter.translate(*centre);
    // The pose's heading counts counter-clockwise; the painter turns
    // clockwise on screen.
    painter.rotate(-model_.pose()->headingDeg);
    painter.fillRect(QRectF(-size / 2, -size / 2, size, size), staleRobot_ ? colours.staleRobot : colours.robot);
    // The heading arrow: a white triangle in the middle half of the square.
    const double half = size / 4;
    QPolygonF arrow;
    arrow << QPointF(0, -half) << QPointF(half * 0.8, half * 0.7) << QPointF(-half * 0.8, half * 0.7);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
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
        rays |= QRectF(ray.line.p1(), ray.line.p2()).normalized().toAlignedRect().adjusted(-4, -4, 4, 4);
    }
    if (rays != requestedRays_) {
        throttle_.request(rays | requestedRays_);
    }
    requestedRays_ = rays;
}

QPointF MapView::widgetPoint(QPointF cell) const
{
    const QPoint origin = model_.window().origin();
    const double size = cellSize();
    return gridTopLeft() + QPointF((cell.y() - origin.y() + 0.5) * size, (cell.x() - origin.x() + 0.5) * size);
}

std::vector<MapView::DrawnRay> MapView::drawnIrRays() const
{
    std::vector<DrawnRay> drawn;
    const auto pose = model_.pose();
    const auto distances = sensors_ ? sensors_->distances() : std::nullopt;
    if (!pose || !distances || !markerCentre()) {
        return drawn;
    }
    for (const IrRay &ray : irRays(*pose, *distances)) {
        drawn.push_back({QLineF(widgetPoint(ray.from), widgetPoint(ray.to)), ray.reading});
    }
    return drawn;
}

// In range: a line to the wall seen, with a dot there. Above the range: a
// dashed line to its end, open there (nothing within it). Below the range:
// a line to the range's start in the warning colour, crossed there.
void MapView::paintIrRays(QPainter &painter) const
{
    const std::vector<DrawnRay> rays = drawnIrRays();
    if (rays.empty()) {
        return;
    }
    const MapColors colours(palette());
    const double width = std::max(1.5, cellSize() / 14);
    const double mark = std::max(3.0, cellSize() / 7);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setClipRect(QRectF(gridTopLeft(), QSizeF(cellSize() * kWindow, cellSize() * kWindow)));
    for (const DrawnRay &ray : rays) {
        const QColor colour = staleRobot_ ? colours.staleRobot
                              : ray.reading == model::IrReading::BelowRange ? colours.irTooNear
                                                                            : colours.irRay;
        QPen pen(colour, width, ray.reading == model::IrReading::AboveRange ? Qt::DashLine : Qt::SolidLine,
                 Qt::FlatCap);
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawLine(ray.line);
        const QPointF end = ray.line.p2();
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
        case model::IrReading::BelowRange: {
            painter.setPen(QPen(colour, width));
            const QPointF d(mark / 2, mark / 2);
            painter.drawLine(end - d, end + d);
            painter.drawLine(end + QPointF(-d.x(), d.y()), end + QPointF(d.x(), -d.y()));
            break;
        }
        }
    }
    painter.restore();
}

void MapView::followHealth(const model::LinkHealth &health)
{
    connect(&health, &model::LinkHealth::healthChanged, this, [this, &health] {
        if (staleRobot_ != !health.isCurrent()) {
            staleRobot_ = !health.isCurrent();
            update();
        }
    });
    staleRobot_ = !health.isCurrent();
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
