// The map's path (pose::PoseTrack), drawn into an image of its own that is
// kept between repaints: a repaint draws only the points added since the last
// one and copies the image, so it costs the same however long the session
// (the track's budget bounds even a full redraw; a segment already drawn is
// not drawn again). The image is drawn anew
// when the window slides, the map is resized or restyled, or the track was
// thinned.
#ifndef RONNY_WIDGETS_MAP_PATH_LAYER_HPP
#define RONNY_WIDGETS_MAP_PATH_LAYER_HPP

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QSize>
#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "pose/pose_track.hpp"

class QPainter;

namespace ronny::widgets {

class MapPathLayer {
public:
    // Where the map's grid is: its top-left corner in widget pixels, the
    // side of a square, and the map square in the window's top-left corner.
    struct Frame {
        QSize widgetSize;
        qreal devicePixelRatio = 1.0;
        QPointF gridTopLeft;
        double cellSize = 0.0;
        QPoint origin;
        QColor colour;
        bool operator==(const Frame &other) const;
    };

    // Brings the image up to date with `track` and draws it.
    void paint(QPainter &painter, const pose::PoseTrack &track, const Frame &frame);
    // The widget position of a point of the map frame.
    static QPointF toWidget(const Frame &frame, double xMm, double yMm);
    // Points the last paint drew into the image (all of them after a
    // redraw, the new ones otherwise): for the bench.
    std::size_t lastDrawnPoints() const { return lastDrawn_; }

private:
    void redraw(const pose::PoseTrack &track);
    void drawFrom(const pose::PoseTrack &track, std::size_t first);
    // Draws the segments of `line` not yet in the image, as polylines of
    // at most kPointsPerPiece points.
    void drawNewSegments(QPainter &painter, const std::vector<QPointF> &line, double pixelsPerPoint);

    // A robot's path crosses itself and runs down the same corridors again
    // and again, and the raster engine fills a wide stroke as one polygon:
    // the cost of one long polyline grows with its overlaps far faster than
    // with its points (16,000 points of a walk in a small maze took 3 s as
    // one polyline). So the image gets each segment once (to the pixel), in
    // short pieces; with round caps the pieces draw the same line.
    static constexpr std::size_t kPointsPerPiece = 4;

    QImage image_;
    Frame frame_;
    std::uint64_t reshapes_ = 0;
    std::size_t drawn_ = 0; // points of the track drawn into the image
    std::size_t lastDrawn_ = 0;
    bool valid_ = false;
    std::unordered_set<uint64_t> segmentsDrawn_; // of the image, by their ends' pixels
};

} // namespace ronny::widgets

#endif
