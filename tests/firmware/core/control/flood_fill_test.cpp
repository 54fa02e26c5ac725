// The three flood fills and route building (2015 system section 5) on hand-made maps.
#include <gtest/gtest.h>

#include "core/control/control_flood_fill.h"
#include "tests/firmware/core/control/control_test_io.hpp"

using control_test::drawMap;
using control_test::routeText;

namespace {

control_coordinate at(uint8_t x, uint8_t y)
{
    return control_coordinate{x, y};
}

class FloodFill : public ::testing::Test {
protected:
    void SetUp() override { control_map_init(&map); }
    control_map map;
    control_flood_fill ff;
    control_route route;
};

// Rows x = 14..16, columns y = 16..18; the start (16,16) is the bottom left.
TEST_F(FloodFill, ToDestinationFollowsDrivableSquares)
{
    drawMap(map, {"...", ".##", "."}, 14, 16);
    ASSERT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 16), at(14, 18), &route), 1);
    EXPECT_EQ(routeText(route), "NNEE");
    EXPECT_EQ(ff.distance[14][18], 4);
    EXPECT_EQ(ff.distance[16][16], 0);
}

TEST_F(FloodFill, ToDestinationUnreachableBehindAWall)
{
    drawMap(map, {"...", "###", "."}, 14, 16);
    EXPECT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 16), at(14, 18), &route), 0);
    EXPECT_EQ(route.length, 0);
}

TEST_F(FloodFill, ToDestinationDoesNotCrossUnexploredSquares)
{
    drawMap(map, {"...", "?##", "."}, 14, 16);
    EXPECT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 16), at(14, 18), &route), 0);
    EXPECT_EQ(route.length, 0);
}

TEST_F(FloodFill, HomeOptimisticCrossesUnexploredSquares)
{
    drawMap(map, {"...", "?##", "."}, 14, 16);
    ASSERT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(14, 18), &route), 1);
    EXPECT_EQ(routeText(route), "WWSS");
}

TEST_F(FloodFill, HomeOptimisticTakesTheShorterUnexploredWay)
{
    // From the goal (13,16): 7 squares home round the known loop, 3 straight
    // down through the unexplored (15,16). Rows x = 12..16, columns 15..19.
    drawMap(map,
            {"#####",
             "#...#",
             "#.#.#",
             "#?#.#",
             "#...#"},
            12, 15);
    ASSERT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(13, 16), &route), 1);
    EXPECT_EQ(routeText(route), "SSS");
    ASSERT_EQ(control_flood_fill_to_destination(&ff, &map, at(13, 16), at(16, 16), &route), 1);
    EXPECT_EQ(routeText(route), "EESSSWW");
}

TEST_F(FloodFill, HomeOptimisticUnreachableWhenWalledIn)
{
    drawMap(map, {"###", "#.#", "###"}, 9, 9);
    EXPECT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(10, 10), &route), 0);
    EXPECT_EQ(route.length, 0);
}

TEST_F(FloodFill, HomeOptimisticOverTheWholeEmptyMap)
{
    // Every square unexplored: the wavefront crosses the whole matrix.
    ASSERT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(1, 1), &route), 1);
    EXPECT_EQ(route.length, 30);
    ASSERT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(31, 31), &route), 1);
    EXPECT_EQ(route.length, 30);
    EXPECT_TRUE(control_same_coordinate(control_route_square(&route, at(31, 31), 30),
                                        control_map_start()));
}

TEST_F(FloodFill, ToUnmappedFindsTheNearestUnexploredSquare)
{
    // From the start (16,16): unexplored (14,16) two squares north and
    // (16,18), (17,17) two squares east. Rows x = 14..16, columns 15..18.
    drawMap(map,
            {"#?#",
             "#.#",
             "#..?"},
            14, 15);
    control_coordinate found{0, 0};
    ASSERT_EQ(control_flood_fill_to_unmapped(&ff, &map, at(16, 16), &found, &route), 1);
    // Equally near: the wavefront grows north before east.
    EXPECT_EQ(found.x, 14);
    EXPECT_EQ(found.y, 16);
    EXPECT_EQ(routeText(route), "NN");

    map.cells[14][16] = CONTROL_CELL_WALL;
    ASSERT_EQ(control_flood_fill_to_unmapped(&ff, &map, at(16, 16), &found, &route), 1);
    EXPECT_EQ(found.x, 16);
    EXPECT_EQ(found.y, 18);
    EXPECT_EQ(routeText(route), "EE");
}

TEST_F(FloodFill, ToUnmappedFailsWhenEverythingReachableIsExplored)
{
    drawMap(map, {"###", "#.#", "###"}, 15, 15);
    EXPECT_EQ(control_flood_fill_to_unmapped(&ff, &map, at(16, 16), nullptr, &route), 0);
    EXPECT_EQ(route.length, 0);
}

TEST_F(FloodFill, ToUnmappedRouteEndsOnTheUnexploredSquare)
{
    drawMap(map,
            {"#?###",
             "#...#",
             "###.#",
             "###.#"},
            13, 13);
    // start (16,16) is row 3, column 3.
    control_coordinate found{0, 0};
    ASSERT_EQ(control_flood_fill_to_unmapped(&ff, &map, at(16, 16), &found, &route), 1);
    EXPECT_EQ(found.x, 13);
    EXPECT_EQ(found.y, 14);
    EXPECT_EQ(routeText(route), "NNWWN");
}

TEST_F(FloodFill, RoutePrefersStraightAheadOnTies)
{
    // Open 3 x 3 block except (15,18): two shortest ways end eastward into
    // (14,18); the builder keeps going east rather than taking the first of
    // the N/E/S/W order, so the route has one turn ("NNEE"), not "ENNE".
    drawMap(map, {"...", "..#", "..."}, 14, 16);
    ASSERT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 16), at(14, 18), &route), 1);
    EXPECT_EQ(routeText(route), "NNEE");
}

TEST_F(FloodFill, RouteTieBreakMirrored)
{
    // Mirror image westward: from (16,18) to (14,16) with (15,16) walled.
    drawMap(map, {"...", "#..", "..."}, 14, 16);
    ASSERT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 18), at(14, 16), &route), 1);
    EXPECT_EQ(routeText(route), "NNWW");
}

TEST_F(FloodFill, RouteOfLengthZeroAtTheTarget)
{
    map.cells[16][16] = CONTROL_CELL_NOT_WALL;
    ASSERT_EQ(control_flood_fill_to_destination(&ff, &map, at(16, 16), at(16, 16), &route), 1);
    EXPECT_EQ(route.length, 0);
}

TEST_F(FloodFill, RouteRejectsAnUnreachedTarget)
{
    control_flood_fill_to_destination(&ff, &map, at(16, 16), at(3, 3), &route);
    EXPECT_EQ(control_flood_route(&ff, at(3, 3), &route), 0);
    EXPECT_EQ(control_flood_route(&ff, at(40, 3), &route), 0);
}

TEST_F(FloodFill, OriginOutsideTheMapIsRejected)
{
    EXPECT_EQ(control_flood_fill_home_optimistic(&ff, &map, at(33, 0), &route), 0);
    EXPECT_EQ(route.length, 0);
}

// A step put before a route (the grab's way back in to the start square).
TEST(Route, PrependPutsTheStepFirstAndKeepsTheRest)
{
    control_route route;
    control_route_clear(&route);
    for (control_direction step : {CONTROL_EAST, CONTROL_EAST, CONTROL_SOUTH, CONTROL_WEST, CONTROL_NORTH})
        ASSERT_EQ(control_route_append(&route, step), 1);
    ASSERT_EQ(control_route_prepend(&route, CONTROL_NORTH), 1);
    EXPECT_EQ(control_test::routeText(route), "NEESWN");
    while (route.length < CONTROL_ROUTE_CAPACITY)
        control_route_append(&route, CONTROL_WEST);
    EXPECT_EQ(control_route_prepend(&route, CONTROL_NORTH), 0); // full
    EXPECT_EQ(control_test::routeText(route).substr(0, 6), "NEESWN");
}

} // namespace
