#include "widgets/map_path_layer.hpp"

#include <QPainter>
#include <QPen>
#include <algorithm>
#include <cmath>
#include <vector>

#include "model/map_window.hpp"
#include "pose/map_area.hpp"

namespace ronny::widgets {

bool MapPathLayer::Frame::operator==(const Frame &other) const
{
    return widgetSize == other.widgetSize && devicePixelRatio == other.devicePixelRatio &&
           gridTopLeft == other.gridTopLeft && cellSize == other.cellSize && origin == other.origin &&
           colour == other.colour;
}

QPointF MapPathLayer::toWidget(const Frame &frame, double xMm, double yMm)
{
    // Rows (x) run down the screen, columns (y) to the right: north is up.
    return frame.gridTopLeft + QPointF((yMm / pose::kSquareMm - frame.origin.y() + 0.5) * frame.cellSize,
                                       (xMm / pose::kSquareMm - frame.origin.x() + 0.5) * frame.cellSize);
}

void MapPathLayer::paint(QPainter &painter, const pose::PoseTrack &track, const Frame &frame)
{
    lastDrawn_ = 0;
    if (!valid_ || !(frame == frame_) || track.reshapes() != reshapes_ || drawn_ > track.points().size()) {
        frame_ = frame;
        redraw(track);
    } else if (drawn_ < track.points().size()) {
        drawFrom(track, drawn_);
    }
    painter.drawImage(QPointF(0, 0), image_);
}

void MapPathLayer::redraw(const pose::PoseTrack &track)
{
    const QSize pixels = frame_.widgetSize * frame_.devicePixelRatio;
    if (image_.size() != pixels) {
        image_ = QImage(pixels, QImage::Format_ARGB32_Premultiplied);
    }
    image_.setDevicePixelRatio(frame_.devicePixelRatio);
    image_.fill(Qt::transparent);
    reshapes_ = track.reshapes();
    valid_ = true;
    drawn_ = 0;
    segmentsDrawn_.clear();
    drawFrom(track, 0);
}

void MapPathLayer::drawNewSegments(QPainter &painter, const std::vector<QPointF> &line, double pixelsPerPoint)
{
    // A segment's ends to the image's pixel, in either order: a segment
    // already in the image is not drawn again.
    const auto pixelOf = [pixelsPerPoint](const QPointF &point) {
        // 16 bits a coordinate: far past any screen (points off the image
        // are clipped anyway).
        const auto bits = [](double pixel) {
            return static_cast<uint64_t>(std::clamp<long>(std::lround(pixel), -32768, 32767) + 32768);
        };
        return bits(point.x() * pixelsPerPoint) << 16 | bits(point.y() * pixelsPerPoint);
    };
    std::vector<QPointF> piece;
    const auto flush = [&] {
        if (piece.size() >= 2) {
            painter.drawPolyline(piece.data(), static_cast<int>(piece.size()));
        }
        piece.clear();
    };
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const uint64_t from = pixelOf(line[i]);
        const uint64_t to = pixelOf(line[i + 1]);
        const uint64_t key = from < to ? from << 32 | to : to << 32 | from;
        if (from == to || !segmentsDrawn_.insert(key).second) {
            flush();
            continue;
        }
        if (piece.empty()) {
            piece.push_back(line[i]);
        }
        piece.push_back(line[i + 1]);
        if (piece.size() == kPointsPerPiece) {
            flush();
        }
    }
    flush();
}

void MapPathLayer::drawFrom(const pose::PoseTrack &track, std::size_t first)
{
    const auto &points = track.points();
    const auto &starts = track.runStarts();
    QPainter painter(&image_);
    painter.setRenderHint(QPainter::Antialiasing);
    // Only the grid: the path may run past the window's edge.
    const double side = frame_.cellSize * model::MapWindow::kWindowSize;
    painter.setClipRect(QRectF(frame_.gridTopLeft, QSizeF(side, side)));
    painter.setPen(QPen(frame_.colour, std::max(2.0, frame_.cellSize / 6), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    // Each run from the last point drawn (to join the new ones to it) on.
    std::vector<QPointF> line;
    const double pixelsPerPoint = frame_.devicePixelRatio;
    auto run = std::upper_bound(starts.begin(), starts.end(), first);
    std::size_t begin = first;
    while (begin < points.size()) {
        const std::size_t end = run == starts.end() ? points.size() : *run;
        const std::size_t from = begin > 0 && (run == starts.begin() || *(run - 1) < begin) ? begin - 1 : begin;
        line.clear();
        for (std::size_t i = from; i < end; ++i) {
            line.push_back(toWidget(frame_, points[i].xMm, points[i].yMm));
        }
        drawNewSegments(painter, line, pixelsPerPoint);
        begin = end;
        if (run != starts.end()) {
            ++run;
        }
    }
    lastDrawn_ = points.size() - first;
    drawn_ = points.size();
}

} // namespace ronny::widgets
