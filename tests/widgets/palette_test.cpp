// Light and dark desktop palettes: the plot's series, its toggles' texts and
// the map's squares are rendered in both, and every colour that carries
// information stays readable against what it is drawn on (contrast ratio)
// and distinct from its neighbours. Renders are left in the tests' output
// folder of the build tree (palette-light-*.png, palette-dark-*.png).
#include <QImage>
#include <QStyle>
#include <QStyleFactory>
#include <gtest/gtest.h>
#include <memory>
#include <set>

#include "model/map_model.hpp"
#include "model/sensor_history.hpp"
#include "tests/support/sensor_samples.hpp"
#include "widgets/map_view.hpp"
#include "widgets/palette_colours.hpp"
#include "widgets/sensor_plot.hpp"
#include "widgets/sensor_plot_panel.hpp"

using namespace ronny::model;
using namespace ronny::test;
using namespace ronny::widgets;

namespace {

// Distinct at a glance: far apart in RGB.
double distance(const QColor &a, const QColor &b)
{
    return std::hypot(a.red() - b.red(), a.green() - b.green(), a.blue() - b.blue());
}

class Palettes : public ::testing::TestWithParam<bool> {
protected:
    QPalette palette() const { return GetParam() ? darkPalette() : lightPalette(); }
    QString name(const char *what) const
    {
        return QStringLiteral(RONNY_TEST_OUTPUT_DIR "/palette-%1-%2.png")
            .arg(GetParam() ? QStringLiteral("dark") : QStringLiteral("light"), QLatin1String(what));
    }
};

} // namespace

TEST_P(Palettes, SeriesAreReadableOnThePlotAndDistinct)
{
    const QPalette colours = palette();
    EXPECT_EQ(isDarkPalette(colours), GetParam());
    for (int series = 0; series < SensorHistory::kSeriesCount; ++series) {
        const QColor colour = seriesColor(series, colours);
        EXPECT_GE(contrastRatio(colour, colours.color(QPalette::Base)), 3.0) << series;
        // The toggles' text stands on the window colour.
        EXPECT_GE(contrastRatio(colour, colours.color(QPalette::Window)), 3.0) << series;
        for (int other = 0; other < series; ++other) {
            EXPECT_GE(distance(colour, seriesColor(other, colours)), 90.0) << series << " and " << other;
        }
    }

    // The rendered plot: the base colour behind, every series' colour drawn.
    // Each series at its own height, so none hides another.
    SensorHistory history;
    for (int step = 0; step <= 150; ++step) {
        const double t = step * 0.2;
        const auto wave = static_cast<uint16_t>(step % 10);
        addRelay(history, t, 100 + wave, 150 + wave, 200 + wave, 250 + wave, 290 + wave);
        addOdometry(history, t + 0.1, 10);
    }
    SensorPlot plot(history);
    plot.setPalette(colours);
    plot.resize(640, 260);
    const QImage image = plot.grab().toImage();
    EXPECT_TRUE(image.save(name("plot")));
    EXPECT_EQ(image.pixelColor(plot.width() / 2, 2), colours.color(QPalette::Base));
    std::set<QRgb> drawn;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            drawn.insert(image.pixel(x, y) & 0xffffff);
        }
    }
    for (int series = 0; series < SensorHistory::kSeriesCount; ++series) {
        EXPECT_TRUE(drawn.count(seriesColor(series, colours).rgb() & 0xffffff)) << "series " << series << " not drawn";
    }
}

TEST_P(Palettes, TheTogglesTakeTheirSeriesColour)
{
    SensorHistory history;
    SensorPlotPanel panel(history);
    panel.setPalette(palette());
    for (int series = 0; series < SensorHistory::kSeriesCount; ++series) {
        EXPECT_TRUE(panel.seriesToggle(series)->styleSheet().contains(seriesColor(series, palette()).name()))
            << series;
    }
    panel.resize(640, 320);
    EXPECT_TRUE(panel.grab().save(name("plot-panel")));
}

TEST_P(Palettes, MapSquaresAreReadableAndDistinct)
{
    MapModel map;
    map.markDrivable(QPoint(16, 16));
    map.markWall(QPoint(16, 15));
    map.markGoal(QPoint(10, 20));
    map.moveRobot(QPoint(15, 16));
    MapView view(map);
    view.setPalette(palette());
    view.resize(17 * 24, 17 * 24);
    const QImage image = view.grab().toImage();
    EXPECT_TRUE(image.save(name("map")));
    const auto at = [&](QPoint cell) {
        const QRectF rect = view.cellRect(cell);
        return image.pixelColor((rect.topLeft() + QPointF(rect.width() / 4, rect.height() / 4)).toPoint());
    };
    const MapColors colours(palette());
    const QColor drivable = at(QPoint(16, 16));
    const QColor wall = at(QPoint(16, 15));
    const QColor goal = at(QPoint(10, 20));
    const QColor robot = at(QPoint(15, 16));
    const QColor unexplored = at(QPoint(20, 20));
    EXPECT_EQ(drivable, colours.drivable);
    EXPECT_EQ(wall, colours.wall);
    if (!GetParam()) {
        EXPECT_EQ(drivable, palette().color(QPalette::Base)); // the desktop's colours, not fixed ones
    }
    // The map keeps its meaning in both themes: walls dark, drivable light.
    EXPECT_GE(drivable.lightnessF(), 0.7) << drivable.name().toStdString();
    EXPECT_LE(wall.lightnessF(), 0.2) << wall.name().toStdString();
    EXPECT_GE(contrastRatio(wall, drivable), 7.0);
    EXPECT_GE(contrastRatio(unexplored, drivable), 1.8);
    EXPECT_GE(contrastRatio(unexplored, wall), 1.8);
    for (const QColor &mark : {goal, robot}) {
        EXPECT_GE(contrastRatio(mark, drivable), 3.0) << mark.name().toStdString();
        EXPECT_GE(distance(mark, unexplored), 90.0) << mark.name().toStdString();
        EXPECT_GE(distance(mark, wall), 90.0) << mark.name().toStdString();
    }
    EXPECT_GE(distance(goal, robot), 90.0);
    EXPECT_GE(contrastRatio(colours.robotArrow, robot), 3.0);
}

TEST_P(Palettes, ThePathDrivenStandsOutOnTheDrivableSquares)
{
    MapModel map;
    for (int x = 12; x <= 18; ++x) {
        map.markDrivable(QPoint(x, 16));
    }
    map.moveRobot(QPoint(18, 16)); // facing north
    for (int step = 0; step < 24; ++step) {
        map.addOdometry(100, 0); // 2.4 m north along the corridor, to (12, 16)
    }
    MapView view(map);
    view.setPalette(palette());
    view.resize(17 * 24, 17 * 24);
    const QImage image = view.grab().toImage();
    EXPECT_TRUE(image.save(name("map-path")));
    const MapColors colours(palette());
    // Drawn: the path's colour on the squares the robot crossed.
    int pathPixels = 0;
    const QRectF crossed = view.cellRect(QPoint(13, 16)).united(view.cellRect(QPoint(17, 16)));
    for (int y = static_cast<int>(crossed.top()); y < static_cast<int>(crossed.bottom()); ++y) {
        for (int x = static_cast<int>(crossed.left()); x < static_cast<int>(crossed.right()); ++x) {
            pathPixels += image.pixelColor(x, y) == colours.path;
        }
    }
    EXPECT_GT(pathPixels, 20);
    EXPECT_GE(contrastRatio(colours.path, colours.drivable), 2.0) << colours.path.name().toStdString();
    EXPECT_GE(distance(colours.path, colours.unexplored), 60.0);
    EXPECT_GE(distance(colours.path, colours.wall), 90.0);
}

INSTANTIATE_TEST_SUITE_P(LightAndDark, Palettes, ::testing::Bool(),
                         [](const auto &info) { return std::string(info.param ? "Dark" : "Light"); });
