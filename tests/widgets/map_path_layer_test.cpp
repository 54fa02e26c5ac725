// The map's path layer: a path driven again and again down the same
// corridor draws exactly what driving it once draws (each segment is in the
// image once, however often the robot passed), and a path added point by
// point draws what a full redraw of it draws.
#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "pose/map_area.hpp"
#include "pose/pose_track.hpp"
#include "widgets/map_path_layer.hpp"

using namespace ronny;
using ronny::widgets::MapPathLayer;

namespace {

// Colour steps an antialiased edge may differ by where two pieces meet.
constexpr int kShade = 48;

MapPathLayer::Frame testFrame()
{
    MapPathLayer::Frame frame;
    frame.widgetSize = QSize(340, 340);
    frame.gridTopLeft = QPointF(0, 0);
    frame.cellSize = 20;
    frame.origin = QPoint(8, 8);
    frame.colour = QColor(40, 90, 200);
    return frame;
}

QImage painted(MapPathLayer &layer, const pose::PoseTrack &track)
{
    QImage image(340, 340, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    layer.paint(painter, track, testFrame());
    return image;
}

// The square centres (16, y) for y from `from` to `to`, in mm.
void driveAlongRow(pose::PoseTrack &track, int from, int to)
{
    const int step = from < to ? 1 : -1;
    for (int y = from; y != to + step; y += step) {
        track.add(16 * pose::kSquareMm, y * pose::kSquareMm, 1);
    }
}

TEST(MapPathLayer, APathDrivenFiftyTimesDrawsWhatDrivingItOnceDraws)
{
    pose::PoseTrack once;
    driveAlongRow(once, 12, 20);
    pose::PoseTrack fifty;
    for (int pass = 0; pass < 25; ++pass) {
        driveAlongRow(fifty, 12, 20);
        driveAlongRow(fifty, 20, 12);
    }
    ASSERT_GT(fifty.points().size(), 20 * once.points().size());
    MapPathLayer onceLayer;
    MapPathLayer fiftyLayer;
    const QImage drawnOnce = painted(onceLayer, once);
    const QImage drawnFifty = painted(fiftyLayer, fifty);
    EXPECT_NE(drawnOnce.pixelColor(170, 170), QColor(Qt::white)) << "the path is drawn";
    EXPECT_EQ(drawnFifty, drawnOnce);
}

TEST(MapPathLayer, PointsAddedOneByOneDrawWhatAFullRedrawDraws)
{
    pose::PoseTrack track;
    MapPathLayer live;
    driveAlongRow(track, 12, 16);
    painted(live, track);
    // On, then back and down another row: new segments and old ones.
    driveAlongRow(track, 17, 20);
    painted(live, track);
    driveAlongRow(track, 19, 14);
    track.add(17 * pose::kSquareMm, 14 * pose::kSquareMm, 1);
    const QImage incremental = painted(live, track);
    EXPECT_EQ(live.lastDrawnPoints(), 7u) << "only the new points";
    MapPathLayer fresh;
    const QImage full = painted(fresh, track);
    // Where the pieces join differs (the antialiased edge of a round cap
    // drawn once or twice), by a shade; nothing is missing or extra.
    int covered = 0;
    int differing = 0;
    for (int y = 0; y < full.height(); ++y) {
        for (int x = 0; x < full.width(); ++x) {
            const QColor a = incremental.pixelColor(x, y);
            const QColor b = full.pixelColor(x, y);
            covered += b != QColor(Qt::white);
            const int most = std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                                       std::abs(a.blue() - b.blue())});
            differing += most > kShade;
        }
    }
    EXPECT_GT(covered, 500);
    EXPECT_EQ(differing, 0);
}

} // namespace
