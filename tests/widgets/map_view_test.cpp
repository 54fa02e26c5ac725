// Rendering the map widget for a known map and checking the colour of cells.
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QTest>
#include <gtest/gtest.h>

#include "tests/support/event_loop.hpp"
#include "widgets/map_panel.hpp"
#include "widgets/map_view.hpp"

using namespace ronny::model;
using namespace ronny::widgets;
using namespace ronny::test;

namespace {
QImage render(MapView &view)
{
    QImage image(view.size(), QImage::Format_ARGB32);
    image.fill(Qt::magenta);
    view.render(&image);
    return image;
}

// The colour near a cell's top-left corner, away from the path line and the
// heading arrow that run through its middle.
QColor cornerColour(const QImage &image, const MapView &view, QPoint cell)
{
    const QRectF rect = view.cellRect(cell);
    EXPECT_FALSE(rect.isEmpty()) << cell.x() << "," << cell.y();
    const QPointF probe = rect.topLeft() + QPointF(rect.width() * 0.25, rect.height() * 0.25);
    return image.pixelColor(probe.toPoint());
}

class MapViewTest : public ::testing::Test {
protected:
    MapViewTest() : view(map) { view.resize(17 * 20, 17 * 20); }
    MapModel map;
    MapView view;
};
} // namespace

TEST_F(MapViewTest, EachKindOfSquareHasItsColour)
{
    map.markDrivable(QPoint(16, 16));
    map.markWall(QPoint(16, 15));
    map.markGoal(QPoint(10, 20));
    map.moveRobot(QPoint(15, 16));
    const QImage image = render(view);
    EXPECT_EQ(cornerColour(image, view, QPoint(16, 16)), MapColors(view.palette()).drivable);
    EXPECT_EQ(cornerColour(image, view, QPoint(16, 15)), MapColors(view.palette()).wall);
    EXPECT_EQ(cornerColour(image, view, QPoint(10, 20)), MapColors(view.palette()).goal);
    EXPECT_EQ(cornerColour(image, view, QPoint(15, 16)), MapColors(view.palette()).robot);
    EXPECT_EQ(cornerColour(image, view, QPoint(20, 20)), MapColors(view.palette()).unexplored);
}

TEST_F(MapViewTest, NorthIsUpAndEastIsRight)
{
    map.markWall(QPoint(15, 16)); // north of the start square
    map.markWall(QPoint(16, 17)); // east of it
    const QRectF start = view.cellRect(QPoint(16, 16));
    EXPECT_LT(view.cellRect(QPoint(15, 16)).center().y(), start.center().y());
    EXPECT_GT(view.cellRect(QPoint(16, 17)).center().x(), start.center().x());
    const QImage image = render(view);
    EXPECT_EQ(image.pixelColor((start.center() + QPointF(0, -start.height())).toPoint()), MapColors(view.palette()).wall);
    EXPECT_EQ(image.pixelColor((start.center() + QPointF(start.width(), 0)).toPoint()), MapColors(view.palette()).wall);
}

TEST_F(MapViewTest, TheSlidWindowShowsDataAtTheEdge)
{
    map.markWall(QPoint(32, 0));
    EXPECT_EQ(map.window().origin(), QPoint(16, 0));
    const QImage image = render(view);
    EXPECT_EQ(cornerColour(image, view, QPoint(32, 0)), MapColors(view.palette()).wall);
    // The bottom-left cell of the widget is that wall.
    const QRectF rect = view.cellRect(QPoint(32, 0));
    EXPECT_NEAR(rect.bottom(), view.height(), rect.height() + 1);
    EXPECT_NEAR(rect.left(), 0, 1);
}

TEST_F(MapViewTest, CellUnderTheMouse)
{
    const QRectF rect = view.cellRect(QPoint(12, 19));
    EXPECT_EQ(view.cellAt(rect.center()), QPoint(12, 19));
    EXPECT_FALSE(view.cellAt(QPointF(-5, -5)).has_value());
}

TEST_F(MapViewTest, HeadingArrowIsDrawnInsideTheRobotSquare)
{
    view.resize(17 * 40, 17 * 40);
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(16, 17)); // heading east
    const QImage image = render(view);
    const QRectF rect = view.cellRect(QPoint(16, 17));
    const auto at = [&](double dx, double dy) {
        return image.pixelColor((rect.center() + QPointF(rect.width() * dx, rect.height() * dy)).toPoint());
    };
    // The arrow's body lies towards the east; behind its base (west) and
    // beside it (north) the square is the robot's blue.
    EXPECT_EQ(at(0.08, 0), QColor(Qt::white));
    EXPECT_EQ(at(-0.22, 0), MapColors(view.palette()).robot);
    EXPECT_EQ(at(0, -0.22), MapColors(view.palette()).robot);

    map.moveRobot(QPoint(17, 17)); // heading south: the arrow turns with it
    const QImage south = render(view);
    const QRectF southRect = view.cellRect(QPoint(17, 17));
    EXPECT_EQ(south.pixelColor((southRect.center() + QPointF(0, southRect.height() * 0.08)).toPoint()),
              QColor(Qt::white));
    EXPECT_EQ(south.pixelColor((southRect.center() + QPointF(0, -southRect.height() * 0.22)).toPoint()),
              MapColors(view.palette()).robot);
}

TEST_F(MapViewTest, TheMarkerMovesAndTurnsWithTheDeadReckonedPose)
{
    view.resize(17 * 40, 17 * 40);
    map.markDrivable(QPoint(16, 16));
    map.markDrivable(QPoint(15, 16));
    map.moveRobot(QPoint(16, 16));
    map.addOdometry(400, 0); // a square north, no position message
    QImage image = render(view);
    EXPECT_EQ(cornerColour(image, view, QPoint(15, 16)), MapColors(view.palette()).robot);
    EXPECT_EQ(cornerColour(image, view, QPoint(16, 16)), MapColors(view.palette()).drivable);

    map.addOdometry(0, 45); // half-way to west: the square marker stands on a corner
    image = render(view);
    const QRectF rect = view.cellRect(QPoint(15, 16));
    const auto at = [&](double dx, double dy) {
        return image.pixelColor((rect.center() + QPointF(rect.width() * dx, rect.height() * dy)).toPoint());
    };
    EXPECT_EQ(at(-0.45, -0.45), MapColors(view.palette()).drivable) << "the corner is left uncovered";
    EXPECT_EQ(at(0, -0.6), MapColors(view.palette()).robot) << "the turned marker reaches past the edge";
    // The arrow points up and to the left (north-west).
    EXPECT_EQ(at(-0.1, -0.1), QColor(Qt::white));
    EXPECT_EQ(at(0, -0.2), MapColors(view.palette()).robot) << "where the unturned arrow would point";
}

TEST_F(MapViewTest, PathIsDrawnFaintlyOverDrivableSquares)
{
    map.markDrivable(QPoint(16, 16));
    map.markDrivable(QPoint(15, 16));
    map.markDrivable(QPoint(14, 16));
    map.moveRobot(QPoint(16, 16));
    map.moveRobot(QPoint(15, 16));
    map.moveRobot(QPoint(14, 16));
    const QImage image = render(view);
    const QColor onPath = image.pixelColor(view.cellRect(QPoint(15, 16)).center().toPoint());
    EXPECT_NE(onPath, MapColors(view.palette()).drivable);
    // Faint: lighter than the robot's own blue.
    EXPECT_GT(onPath.lightness(), MapColors(view.palette()).robot.lightness());
    EXPECT_EQ(cornerColour(image, view, QPoint(15, 16)), MapColors(view.palette()).drivable);
}

TEST(MapPanel, NamesTheSquareUnderTheMouse)
{
    MapModel map;
    MapPanel panel(map);
    panel.resize(500, 560);
    panel.show();
    map.markWall(QPoint(12, 19));
    const QPoint at = panel.view()->cellRect(QPoint(12, 19)).center().toPoint();
    QTest::mouseMove(panel.view(), at);
    EXPECT_TRUE(QTest::qWaitFor([&] { return panel.hoverText().contains(QStringLiteral("x 12, y 19")); }, 1000))
        << panel.hoverText().toStdString();
    EXPECT_TRUE(panel.hoverText().contains(QStringLiteral("wall")));
    map.markDrivable(QPoint(12, 19));
    EXPECT_TRUE(panel.hoverText().contains(QStringLiteral("drivable")));
    // Reset map clears it.
    QTest::mouseClick(panel.resetButton(), Qt::LeftButton);
    EXPECT_EQ(map.count(CellState::Drivable), 0);
}

namespace {
// The regions of the paint events a widget receives.
class PaintSpy : public QObject {
public:
    explicit PaintSpy(QWidget *widget) { widget->installEventFilter(this); }
    std::vector<QRect> painted;

protected:
    bool eventFilter(QObject *, QEvent *event) override
    {
        if (event->type() == QEvent::Paint) {
            painted.push_back(static_cast<QPaintEvent *>(event)->region().boundingRect());
        }
        return false;
    }
};
} // namespace

TEST_F(MapViewTest, RepaintsAtMostThirtyTimesASecondAndOnlyTheMarkerForOdometry)
{
    map.moveRobot(QPoint(16, 16));
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    spin(100);
    PaintSpy spy(&view);
    // Odometry every 5 ms for a second: 200 changes of the model.
    QElapsedTimer clock;
    clock.start();
    int changes = 0;
    while (clock.elapsed() < 1000) {
        map.addOdometry(8, 0); // 0.4 px a change: each one moves the marker
        ++changes;
        spin(5);
    }
    spin(100);
    const int flushes = view.paintThrottle().flushCount();
    std::printf("%d model changes in %lld ms: %d repaints asked, %zu paint events\n", changes,
                static_cast<long long>(clock.elapsed()), flushes, spy.painted.size());
    EXPECT_GT(changes, 60);
    EXPECT_LE(flushes, static_cast<int>(clock.elapsed() / PaintThrottle::kIntervalMs) + 2);
    EXPECT_GE(flushes, 5);
    ASSERT_FALSE(spy.painted.empty());
    // Only around the marker: a few squares, not the whole grid.
    const double cell = view.cellRect(QPoint(16, 16)).width();
    for (const QRect &region : spy.painted) {
        EXPECT_LE(region.width(), 3 * cell) << region.width();
        EXPECT_LE(region.height(), 4 * cell) << region.height();
    }
    // New map data repaints the grid.
    spy.painted.clear();
    map.markWall(QPoint(8, 8));
    ASSERT_TRUE(waitUntil([&] { return !spy.painted.empty(); }, 1000));
    EXPECT_EQ(spy.painted.back(), view.rect());
}

TEST_F(MapViewTest, ATurnInPlaceRepaintsTheMarker)
{
    // Held A turns the robot where it stands: the marker's rectangle stays,
    // its heading does not (the marker went on pointing north until the
    // robot next drove).
    view.resize(17 * 40, 17 * 40);
    map.moveRobot(QPoint(16, 16));
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    spin(100);
    PaintSpy spy(&view);
    map.addOdometry(0, 90);
    ASSERT_TRUE(waitUntil([&] { return !spy.painted.empty(); }, 1000)) << "no repaint for a turn";
    EXPECT_TRUE(spy.painted.back().contains(view.markerRect()));
    // What the screen shows now: the arrow points west (left).
    const QImage shown = view.grab().toImage();
    const QRectF rect = view.cellRect(QPoint(16, 16));
    const QColor arrow = shown.pixelColor((rect.center() + QPointF(-rect.width() * 0.12, 0)).toPoint());
    EXPECT_EQ(arrow, MapColors(view.palette()).robotArrow);
    EXPECT_EQ(shown.pixelColor((rect.center() + QPointF(0, -rect.height() * 0.2)).toPoint()),
              MapColors(view.palette()).robot)
        << "where the unturned arrow would point";
}

TEST_F(MapViewTest, AnUnknownHeadingIsADiscAndAnUnknownPositionIsGrey)
{
    view.resize(17 * 40, 17 * 40);
    // The 2015 robot in manual mode: its odometry has no rotation.
    map.apply(ronny::Msg<RONNY_MSG_MANUAL_MODE>{}, 0.0);
    ronny::Msg<RONNY_MSG_ODOMETRY_2015> drive;
    drive.distance_mm = 100;
    map.apply(drive, 0.5);
    ASSERT_TRUE(map.pose().has_value());
    EXPECT_TRUE(view.showsStaleRobot());
    EXPECT_TRUE(view.markerToolTip().contains(QStringLiteral("heading unknown"))) << view.markerToolTip().toStdString();
    EXPECT_TRUE(view.staleReason().contains(QStringLiteral("2015"))) << view.staleReason().toStdString();
    const QImage image = render(view);
    const QRectF rect = view.cellRect(QPoint(17, 16));
    // A grey disc: its middle is the greyed robot colour, a corner of its
    // square is not covered.
    EXPECT_EQ(image.pixelColor(rect.center().toPoint()), MapColors(view.palette()).staleRobot);
    EXPECT_NE(image.pixelColor((rect.topLeft() + QPointF(2, 2)).toPoint()), MapColors(view.palette()).staleRobot);
}

TEST_F(MapViewTest, WallsTheStationSawHaveAColourOfTheirOwn)
{
    map.moveRobot(QPoint(16, 16)); // facing north
    for (int i = 0; i < 3; ++i)
        map.seeWithIr({140, 140, 140, 140, 230});
    const QImage image = render(view);
    const MapColors colours(view.palette());
    EXPECT_EQ(cornerColour(image, view, QPoint(16, 15)), colours.seenWall);
    EXPECT_EQ(cornerColour(image, view, QPoint(15, 16)), colours.seenWall);
    EXPECT_NE(colours.seenWall, colours.wall);
    map.markWall(QPoint(16, 15)); // now the robot's own
    EXPECT_EQ(cornerColour(render(view), view, QPoint(16, 15)), colours.wall);
}

// The five IR readings as rays from the marker, placed by the 2015 robot's
// sensor mounts (45 mm ahead of and 60 mm left or right of the axle's
// middle for the front side sensors, 45 mm behind for the rear ones, the
// long-range sensor 30 mm behind it, looking ahead) at the map's scale of
// 400 mm a square: at 40 px a square, 10 mm a pixel.
TEST_F(MapViewTest, TheIrReadingsAreRaysFromTheMarkerAtTheMapsScale)
{
    view.resize(17 * 40, 17 * 40);
    RobotState robot;
    view.followSensors(robot);
    EXPECT_TRUE(view.drawnIrRays().empty()) << "no readings, no rays";
    map.markDrivable(QPoint(16, 16));
    map.moveRobot(QPoint(16, 16)); // facing north
    // left rear too near, left front a wall 200 mm away, right front
    // nothing within range, right rear 150 mm, front 400 mm.
    robot.setDistances({RONNY_IR_BELOW_RANGE, 200, RONNY_IR_ABOVE_RANGE, 150, 400});
    const std::vector<MapView::DrawnRay> rays = view.drawnIrRays();
    ASSERT_EQ(rays.size(), 5u);
    const QPointF centre = view.cellRect(QPoint(16, 16)).center();
    const auto expectRay = [&](int sensor, QPointF from, QPointF to, IrReading reading) {
        const MapView::DrawnRay &ray = rays[static_cast<std::size_t>(sensor)];
        EXPECT_NEAR(ray.line.p1().x(), centre.x() + from.x(), 0.01) << sensor;
        EXPECT_NEAR(ray.line.p1().y(), centre.y() + from.y(), 0.01) << sensor;
        EXPECT_NEAR(ray.line.p2().x(), centre.x() + to.x(), 0.01) << sensor;
        EXPECT_NEAR(ray.line.p2().y(), centre.y() + to.y(), 0.01) << sensor;
        EXPECT_EQ(ray.reading, reading) << sensor;
    };
    // West is left, north is up; a pixel is 10 mm.
    expectRay(0, {-6, 4.5}, {-6 - 7.1, 4.5}, IrReading::BelowRange);  // to the range's start, 71 mm
    expectRay(1, {-6, -4.5}, {-26, -4.5}, IrReading::InRange);
    expectRay(2, {6, -4.5}, {6 + 30.4, -4.5}, IrReading::AboveRange); // to the range's end, 304 mm
    expectRay(3, {6, 4.5}, {21, 4.5}, IrReading::InRange);
    expectRay(4, {0, 3}, {0, -37}, IrReading::InRange);

    const QImage image = render(view);
    const MapColors colours(view.palette());
    const auto at = [&](double dx, double dy) { return image.pixelColor((centre + QPointF(dx, dy)).toPoint()); };
    EXPECT_EQ(at(-24, -5), colours.irRay) << "the left front ray, over the unexplored square west";
    EXPECT_EQ(at(0, -30), colours.irRay) << "the front ray, in the square north";
    EXPECT_EQ(at(0, -46), colours.unexplored) << "nothing beyond the front reading";
    EXPECT_EQ(at(-13.1, 4.5), colours.irTooNear) << "the cross where the too-near reading's range begins";
    EXPECT_EQ(at(-30, 4.5), colours.unexplored);

    // Turned to face west (90 degrees counter-clockwise, as the estimate
    // takes it: within a few degrees): the front ray points left, 400 mm.
    map.addOdometry(0, 90);
    const std::vector<MapView::DrawnRay> turned = view.drawnIrRays();
    ASSERT_EQ(turned.size(), 5u);
    EXPECT_NEAR(turned[4].line.angle(), 180.0, 3.0);
    EXPECT_NEAR(turned[4].line.length(), 40.0, 0.01);
    EXPECT_LT(turned[4].line.p2().x(), centre.x() - 30);
}
