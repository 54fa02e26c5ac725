// The block extremes of a series give the same lowest and highest points
// (the first of equals) and the same gaps as walking every point, over
// ranges of any length and alignment, while the oldest points are dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "model/series_extremes.hpp"

using ronny::model::SeriesExtremes;

namespace {
SeriesExtremes::Extremes walkAll(const std::vector<QPointF> &points, std::size_t from, std::size_t to)
{
    SeriesExtremes::Extremes found;
    for (std::size_t i = from; i < to; ++i) {
        const double y = points[i].y();
        if (std::isnan(y)) {
            found.gap = true;
            continue;
        }
        if (!found.low || y < points[*found.low].y()) {
            found.low = i;
        }
        if (!found.high || y > points[*found.high].y()) {
            found.high = i;
        }
    }
    return found;
}
} // namespace

TEST(SeriesExtremes, AgreeWithWalkingEveryPointWhileTheOldestAreDropped)
{
    std::mt19937 random(15);
    std::uniform_int_distribution<int> value(-20, 20); // few values: many ties
    std::uniform_int_distribution<int> percent(0, 99);
    std::vector<QPointF> points;
    SeriesExtremes extremes;
    for (int round = 0; round < 40; ++round) {
        const int added = std::uniform_int_distribution<int>(0, 700)(random);
        for (int i = 0; i < added; ++i) {
            const double y = percent(random) < 4 ? std::numeric_limits<double>::quiet_NaN() : value(random);
            points.emplace_back(static_cast<double>(points.size()), y);
            extremes.appended(points);
        }
        if (percent(random) < 50 && !points.empty()) {
            const auto count = std::uniform_int_distribution<std::size_t>(0, points.size())(random);
            points.erase(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(count));
            extremes.droppedOldest(count);
        }
        for (int query = 0; query < 60 && !points.empty(); ++query) {
            std::uniform_int_distribution<std::size_t> index(0, points.size());
            std::size_t from = index(random);
            std::size_t to = index(random);
            if (from > to) {
                std::swap(from, to);
            }
            const auto expected = walkAll(points, from, to);
            const auto got = extremes.in(points, from, to);
            ASSERT_EQ(got.low, expected.low) << "round " << round << " [" << from << ", " << to << ")";
            ASSERT_EQ(got.high, expected.high) << "round " << round << " [" << from << ", " << to << ")";
            ASSERT_EQ(got.gap, expected.gap) << "round " << round << " [" << from << ", " << to << ")";
        }
    }
    points.clear();
    extremes.clear();
    points.emplace_back(0, 7);
    extremes.appended(points);
    EXPECT_EQ(extremes.in(points, 0, 1).low, std::optional<std::size_t>(0));
}
