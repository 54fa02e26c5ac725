#include "model/series_extremes.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::model {

namespace {
// The extremes found so far, with their values. Strict comparisons keep the
// first of equal values, as walking the points in order would.
struct Search {
    SeriesExtremes::Extremes found;
    double low = 0;
    double high = 0;

    void offer(double lowValue, std::size_t lowAt, double highValue, std::size_t highAt)
    {
        if (!found.low || lowValue < low) {
            low = lowValue;
            found.low = lowAt;
        }
        if (!found.high || highValue > high) {
            high = highValue;
            found.high = highAt;
        }
    }

    void walk(const std::vector<QPointF> &points, std::size_t from, std::size_t to)
    {
        for (std::size_t i = from; i < to; ++i) {
            const double y = points[i].y();
            if (std::isnan(y)) {
                found.gap = true;
            } else {
                offer(y, i, y, i);
            }
        }
    }
};
} // namespace

void SeriesExtremes::appended(const std::vector<QPointF> &points)
{
    const std::size_t position = dropped_ + points.size() - 1;
    const std::size_t number = position / kBlockPoints;
    if (number - firstBlock_ == blocks_.size()) {
        blocks_.emplace_back();
    }
    Block &block = blocks_.back();
    const double y = points.back().y();
    const auto offset = static_cast<uint8_t>(position % kBlockPoints);
    if (std::isnan(y)) {
        block.gap = true;
        return;
    }
    if (!block.any || y < block.low) {
        block.low = y;
        block.lowAt = offset;
    }
    if (!block.any || y > block.high) {
        block.high = y;
        block.highAt = offset;
    }
    block.any = true;
}

void SeriesExtremes::droppedOldest(std::size_t count)
{
    dropped_ += count;
    const std::size_t gone = std::min(blocks_.size(), dropped_ / kBlockPoints - firstBlock_);
    blocks_.erase(blocks_.begin(), blocks_.begin() + static_cast<std::ptrdiff_t>(gone));
    firstBlock_ += gone;
}

void SeriesExtremes::clear()
{
    blocks_.clear();
    dropped_ = 0;
    firstBlock_ = 0;
}

SeriesExtremes::Extremes SeriesExtremes::in(const std::vector<QPointF> &points, std::size_t from,
                                            std::size_t to) const
{
    Search search;
    // The whole blocks inside the range, by their numbers.
    const std::size_t firstWhole = (dropped_ + from + kBlockPoints - 1) / kBlockPoints;
    const std::size_t endWhole = (dropped_ + to) / kBlockPoints;
    if (firstWhole >= endWhole) {
        search.walk(points, from, to);
        return search.found;
    }
    const std::size_t wholeFrom = firstWhole * kBlockPoints - dropped_;
    const std::size_t wholeTo = endWhole * kBlockPoints - dropped_;
    search.walk(points, from, wholeFrom);
    for (std::size_t number = firstWhole; number < endWhole; ++number) {
        const Block &block = blocks_[number - firstBlock_];
        const std::size_t start = number * kBlockPoints - dropped_;
        search.found.gap = search.found.gap || block.gap;
        if (block.any) {
            search.offer(block.low, start + block.lowAt, block.high, start + block.highAt);
        }
    }
    search.walk(points, wholeTo, to);
    return search.found;
}

} // namespace ronny::model
