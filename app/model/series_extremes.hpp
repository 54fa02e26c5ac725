// The minimum and maximum of every block of kBlockPoints points of one
// series, so that a plot column holding thousands of points takes their
// extremes from a few blocks and walks raw points only at its two ends: a
// repaint then costs the same however long the history grows.
//
// Blocks are numbered by the points' positions since the series began (or
// was last cleared), so dropping the oldest points drops whole blocks and
// never renumbers the others. A block that lost some of its points to a drop
// keeps stale extremes, but it is never used whole: every range it could be
// used for starts at or after the first kept point.
#ifndef RONNY_MODEL_SERIES_EXTREMES_HPP
#define RONNY_MODEL_SERIES_EXTREMES_HPP

#include <QPointF>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ronny::model {

class SeriesExtremes {
public:
    static constexpr std::size_t kBlockPoints = 64;

    // Of a range of points: where its first lowest and first highest values
    // are (indices into the series; none when every point is a gap), and
    // whether a gap (NaN) lies in it.
    struct Extremes {
        std::optional<std::size_t> low;
        std::optional<std::size_t> high;
        bool gap = false;
    };

    // After points.push_back(): takes in the new last point.
    void appended(const std::vector<QPointF> &points);
    // After erasing the `count` oldest points.
    void droppedOldest(std::size_t count);
    void clear();

    // The extremes of points[from, to): the same answer as walking them all.
    Extremes in(const std::vector<QPointF> &points, std::size_t from, std::size_t to) const;

private:
    struct Block {
        double low = 0;
        double high = 0;
        uint8_t lowAt = 0; // offset in the block
        uint8_t highAt = 0;
        bool any = false; // holds a value that is not a gap
        bool gap = false;
    };
    static_assert(kBlockPoints <= 256, "offsets in a block are bytes");

    std::vector<Block> blocks_;
    std::size_t dropped_ = 0;    // points dropped since the series began
    std::size_t firstBlock_ = 0; // the number of blocks_[0]
};

} // namespace ronny::model

#endif
