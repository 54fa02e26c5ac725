/*
 * Compass directions and map coordinates of the control unit (2015 system
 * section 5): x is the row, y the column; north decreases x, east increases
 * y. The robot starts at the start square facing north.
 */
#ifndef CONTROL_COMPASS_H
#define CONTROL_COMPASS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Clockwise order, so "turn right" is +1 and "turn left" is +3 (mod 4). */
typedef enum {
    CONTROL_NORTH = 0,
    CONTROL_EAST = 1,
    CONTROL_SOUTH = 2,
    CONTROL_WEST = 3
} control_direction;

#define CONTROL_DIRECTION_COUNT 4u

typedef struct {
    uint8_t x; /* row, 0..32 */
    uint8_t y; /* column, 0..32 */
} control_coordinate;

/* The neighbour one square away in a direction. The caller keeps
 * coordinates inside the map: the border ring is wall, so a robot inside
 * never steps off the map. */
control_coordinate control_step(control_coordinate from, control_direction direction);

control_direction control_turn_left(control_direction direction);
control_direction control_turn_right(control_direction direction);
control_direction control_opposite(control_direction direction);

/* Quarter turns clockwise from one heading to another, in -1..2
 * (-1 = a left turn, 2 = about turn). */
int8_t control_quarter_turns(control_direction from, control_direction to);

int control_same_coordinate(control_coordinate a, control_coordinate b);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_COMPASS_H */
