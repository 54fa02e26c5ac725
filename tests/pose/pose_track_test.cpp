// The map path's points (pose_track.hpp): runs never joined, bounded however
// long the session.
#include <gtest/gtest.h>

#include <cmath>

#include "pose/pose_track.hpp"

namespace ronny::pose {
namespace {

TEST(PoseTrack, KeepsPointsFartherApartThanItsSpacing)
{
    PoseTrack track;
    EXPECT_TRUE(track.add(0, 0, 1));
    EXPECT_FALSE(track.add(3, 4, 1)); // 5 mm
    EXPECT_TRUE(track.add(6, 8, 1));  // 10 mm
    EXPECT_EQ(track.points().size(), 2u);
    EXPECT_EQ(track.runCount(), 1u);
}

TEST(PoseTrack, RunsAreNeverJoined)
{
    PoseTrack track;
    track.add(0, 0, 1);
    track.add(100, 0, 1);
    track.add(5000, 0, 2); // a new session, a restart, a jump
    track.add(5100, 0, 2);
    ASSERT_EQ(track.runCount(), 2u);
    EXPECT_EQ(track.runEnd(0), 2u);
    EXPECT_EQ(track.runBegin(1), 2u);
    EXPECT_EQ(track.runEnd(1), 4u);
    // A run of one point draws nothing and gives way to the next.
    track.add(0, 9000, 3);
    track.add(0, 9500, 4);
    EXPECT_EQ(track.runCount(), 3u);
    EXPECT_EQ(track.points().size(), 5u);
}

TEST(PoseTrack, AMillionPointsStayWithinTheBudgetWithTheNewestAsTheyWere)
{
    PoseTrack track;
    const auto zigzag = [](int i) { return std::pair<double, double>(i * 20.0, (i % 2) * 400.0); };
    const int total = 1000000;
    for (int i = 0; i < total; ++i) {
        const auto [x, y] = zigzag(i);
        track.add(x, y, 7);
        ASSERT_LE(track.points().size(), PoseTrack::kBudget);
    }
    EXPECT_EQ(track.kept(), static_cast<uint64_t>(total));
    EXPECT_EQ(track.runCount(), 1u);
    // Its first and last points are the path's, and the newest quarter of
    // the budget is every point as added.
    EXPECT_FLOAT_EQ(track.points().front().xMm, 0.0f);
    const std::size_t size = track.points().size();
    for (std::size_t back = 0; back < PoseTrack::kBudget / 4 - 1; ++back) {
        const auto [x, y] = zigzag(total - 1 - static_cast<int>(back));
        ASSERT_FLOAT_EQ(track.points()[size - 1 - back].xMm, static_cast<float>(x)) << back;
        ASSERT_FLOAT_EQ(track.points()[size - 1 - back].yMm, static_cast<float>(y)) << back;
    }
}

TEST(PoseTrack, AFloodOfShortRunsIsBoundedToo)
{
    PoseTrack track;
    for (int i = 0; i < 200000; ++i) {
        track.add(0, 0, 2 * static_cast<uint64_t>(i));
        track.add(400, 0, 2 * static_cast<uint64_t>(i));
        ASSERT_LE(track.points().size(), PoseTrack::kBudget);
    }
    EXPECT_GT(track.runCount(), 100u);
}

TEST(PoseTrack, ClearForgetsThePoints)
{
    PoseTrack track;
    track.add(0, 0, 1);
    track.add(100, 0, 1);
    const auto reshapes = track.reshapes();
    track.clear();
    EXPECT_TRUE(track.points().empty());
    EXPECT_EQ(track.runCount(), 0u);
    EXPECT_GT(track.reshapes(), reshapes);
}

} // namespace
} // namespace ronny::pose
