// Rendering the map widget for a known map and checking the colour of cells.
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QTest>
#include <gtest/gtest.h>

#include "widgets/map_panel.hpp"
#include "widgets/map_view.hpp"

using namespace ronny::model;
using namespace ronny::widgets;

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
