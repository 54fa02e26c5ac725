// The sliding rules of the 17x17 view window over the 33x33 map.
#include <gtest/gtest.h>

#include "model/map_window.hpp"

using namespace ronny::model;

TEST(MapWindow, StartsCentredOnTheStartSquare)
{
    MapWindow window;
    EXPECT_EQ(window.origin(), QPoint(8, 8));
    EXPECT_TRUE(window.contains(QPoint(16, 16)));
    EXPECT_TRUE(window.contains(QPoint(8, 24)));
    EXPECT_FALSE(window.contains(QPoint(7, 16)));
    EXPECT_FALSE(window.contains(QPoint(16, 25)));
}

TEST(MapWindow, DataInsideTheWindowDoesNotMoveIt)
{
    MapWindow window;
    EXPECT_FALSE(window.include(QPoint(8, 8)));
    EXPECT_FALSE(window.include(QPoint(24, 24)));
    EXPECT_EQ(window.origin(), QPoint(8, 8));
}

TEST(MapWindow, SlidesByTheLeastDistanceToShowNewData)
{
    MapWindow window;
    EXPECT_TRUE(window.include(QPoint(5, 16))); // three rows north of the window
    EXPECT_EQ(window.origin(), QPoint(5, 8));
    EXPECT_TRUE(window.include(QPoint(16, 27))); // three columns east
    EXPECT_EQ(window.origin(), QPoint(5, 11));
    EXPECT_TRUE(window.contains(QPoint(5, 16)));
    EXPECT_TRUE(window.contains(QPoint(16, 27)));
}

TEST(MapWindow, KeepsAllDataVisibleWhileItFits)
{
    MapWindow window;
    // A maze 17 squares tall whose data arrives from both ends.
    window.include(QPoint(2, 16));
    window.include(QPoint(18, 16));
    EXPECT_EQ(window.origin().x(), 2);
    for (int row = 2; row <= 18; ++row) {
        EXPECT_TRUE(window.contains(QPoint(row, 16))) << row;
    }
}

TEST(MapWindow, DataAtTheMapsEdgesClampsTheWindowInsideTheMap)
{
    MapWindow window;
    window.include(QPoint(0, 0));
    EXPECT_EQ(window.origin(), QPoint(0, 0));
    EXPECT_TRUE(window.contains(QPoint(0, 0)));

    MapWindow other;
    other.include(QPoint(32, 32));
    EXPECT_EQ(other.origin(), QPoint(16, 16));
    EXPECT_TRUE(other.contains(QPoint(32, 32)));

    MapWindow corner;
    corner.include(QPoint(0, 32));
    EXPECT_EQ(corner.origin(), QPoint(0, 16));
}

TEST(MapWindow, DataWiderThanTheWindowKeepsTheNewestVisible)
{
    MapWindow window;
    window.include(QPoint(0, 16));
    window.include(QPoint(30, 16)); // 31 rows apart: cannot all be shown
    EXPECT_TRUE(window.contains(QPoint(30, 16)));
    EXPECT_EQ(window.origin().x(), 14);
    window.include(QPoint(1, 16));
    EXPECT_TRUE(window.contains(QPoint(1, 16)));
}

TEST(MapWindow, ResetForgetsDataAndRecentres)
{
    MapWindow window;
    window.include(QPoint(0, 0));
    window.reset();
    EXPECT_EQ(window.origin(), QPoint(8, 8));
    EXPECT_TRUE(window.dataBounds().isNull());
}
