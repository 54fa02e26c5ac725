// The map's path (pose::PoseTrack), drawn into an image of its own that is
// kept between repaints: a repaint draws only the points added since the last
// one and copies the image, so it costs the same however long the session
// (the track's budget bounds even a full redraw). The image is drawn anew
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

    QImage image_;
    Frame frame_;
    std::uint64_t reshapes_ = 0;
    std::size_t drawn_ = 0; // points of the track drawn into the image
    std::size_t lastDrawn_ = 0;
    bool valid_ = false;
};

} // namespace ronny::widgets

#endif
