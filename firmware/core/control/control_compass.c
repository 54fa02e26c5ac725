/* Compass directions and coordinates; see control_compass.h. */
#include "core/control/control_compass.h"

control_coordinate control_step(control_coordinate from, control_direction direction)
{
    control_coordinate to = from;
    switch (direction) {
    case CONTROL_NORTH:
        to.x = (uint8_t)(from.x - 1u);
        break;
    case CONTROL_EAST:
        to.y = (uint8_t)(from.y + 1u);
        break;
    case CONTROL_SOUTH:
        to.x = (uint8_t)(from.x + 1u);
        break;
    case CONTROL_WEST:
        to.y = (uint8_t)(from.y - 1u);
        break;
    }
    return to;
}

control_direction control_turn_left(control_direction direction)
{
    return (control_direction)((direction + 3u) % CONTROL_DIRECTION_COUNT);
}

control_direction control_turn_right(control_direction direction)
{
    return (control_direction)((direction + 1u) % CONTROL_DIRECTION_COUNT);
}

control_direction control_opposite(control_direction direction)
{
    return (control_direction)((direction + 2u) % CONTROL_DIRECTION_COUNT);
}

int8_t control_quarter_turns(control_direction from, control_direction to)
{
    int8_t turns = (int8_t)(((unsigned)to + CONTROL_DIRECTION_COUNT - (unsigned)from) %
                            CONTROL_DIRECTION_COUNT);
    return turns == 3 ? (int8_t)-1 : turns;
}

int control_same_coordinate(control_coordinate a, control_coordinate b)
{
    return a.x == b.x && a.y == b.y;
}
