/*
 * The three flood fills of 2015 system section 5: breadth-first wavefronts over
 * the map that write each square's distance (in squares) from the origin
 * into a second 33 x 33 matrix, stop as soon as their target has a
 * distance, and then build the route backwards from the target
 * (control_flood_route).
 *
 *   to_destination   through NOT_WALL squares until the destination is reached
 *   to_unmapped      through NOT_WALL squares until an UNMAPPED square is reached
 *   home_optimistic  through every square that is not WALL until the start
 *
 * Each returns 1 and fills *route when the target was reached, 0 (with an
 * empty route) when it cannot be reached.
 */
#ifndef CONTROL_FLOOD_FILL_H
#define CONTROL_FLOOD_FILL_H

#include <stdint.h>

#include "core/control/control_compass.h"
#include "core/control/control_map.h"
#include "core/control/control_route.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Distance of a square the wavefront has not reached. */
#define CONTROL_FF_UNREACHED 255u

/* Squares the wavefront queue holds. A breadth-first fill holds at most two
 * consecutive distance rings at once; in the open 31 x 31 interior a ring
 * crosses each row at most twice (2 x 62 squares), and walls make rings
 * smaller in practice. Twice that leaves a wide margin; should a fill ever
 * run out of room it reports "not reached" instead of writing past it. */
#define CONTROL_FF_QUEUE_CAPACITY 256u

typedef struct {
    uint8_t distance[CONTROL_MAP_SIZE][CONTROL_MAP_SIZE];
    uint16_t queue[CONTROL_FF_QUEUE_CAPACITY]; /* x * CONTROL_MAP_SIZE + y */
} control_flood_fill;

int control_flood_fill_to_destination(control_flood_fill *ff, const control_map *map,
                                      control_coordinate origin, control_coordinate destination,
                                      control_route *route);

/* *found receives the unexplored square reached (may be NULL). */
int control_flood_fill_to_unmapped(control_flood_fill *ff, const control_map *map,
                                   control_coordinate origin, control_coordinate *found,
                                   control_route *route);

int control_flood_fill_home_optimistic(control_flood_fill *ff, const control_map *map,
                                       control_coordinate origin, control_route *route);

/*
 * Builds the route from the fill's origin to `target` out of ff->distance
 * (2015's calculate_route): walking back from the target, each step goes to
 * a neighbour one closer to the origin; where several tie, the one that
 * keeps the direction of the step already chosen after it wins (straight
 * ahead), else the first of north, east, south, west. Returns 0 when the
 * target has no distance.
 */
int control_flood_route(const control_flood_fill *ff, control_coordinate target,
                        control_route *route);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_FLOOD_FILL_H */
