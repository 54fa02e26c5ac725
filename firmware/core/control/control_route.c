/* Routes of compass directions, packed two bits per step; see control_route.h. */
#include "core/control/control_route.h"

void control_route_clear(control_route *route)
{
    route->length = 0;
    for (uint8_t i = 0; i < sizeof route->packed; ++i) {
        route->packed[i] = 0;
    }
}

control_direction control_route_step(const control_route *route, uint8_t index)
{
    if (index >= route->length) {
        return CONTROL_NORTH;
    }
    uint8_t shift = (uint8_t)((index & 3u) * 2u);
    return (control_direction)((route->packed[index >> 2] >> shift) & 3u);
}

void control_route_set_step(control_route *route, uint8_t index, control_direction direction)
{
    if (index >= CONTROL_ROUTE_CAPACITY) {
        return;
    }
    uint8_t shift = (uint8_t)((index & 3u) * 2u);
    uint8_t byte = route->packed[index >> 2];
    byte = (uint8_t)(byte & ~(3u << shift));
    route->packed[index >> 2] = (uint8_t)(byte | (((unsigned)direction & 3u) << shift));
}

int control_route_append(control_route *route, control_direction direction)
{
    if (route->length >= CONTROL_ROUTE_CAPACITY) {
        return 0;
    }
    control_route_set_step(route, route->length, direction);
    ++route->length;
    return 1;
}

int control_route_prepend(control_route *route, control_direction direction)
{
    if (route->length >= CONTROL_ROUTE_CAPACITY) {
        return 0;
    }
    for (uint8_t i = route->length; i > 0u; --i) {
        control_route_set_step(route, i, control_route_step(route, (uint8_t)(i - 1u)));
    }
    control_route_set_step(route, 0, direction);
    ++route->length;
    return 1;
}

control_direction control_route_pop(control_route *route)
{
    if (route->length == 0u) {
        return CONTROL_NORTH;
    }
    uint8_t last_index = (uint8_t)(route->length - 1u);
    control_direction last = control_route_step(route, last_index);
    route->length = last_index;
    return last;
}

control_coordinate control_route_square(const control_route *route, control_coordinate from,
                                        uint8_t count)
{
    control_coordinate at = from;
    if (count > route->length) {
        count = route->length;
    }
    for (uint8_t i = 0; i < count; ++i) {
        at = control_step(at, control_route_step(route, i));
    }
    return at;
}

int16_t control_route_index_of(const control_route *route, control_coordinate from,
                               control_coordinate at)
{
    control_coordinate square = from;
    for (uint16_t i = 0; i <= route->length; ++i) {
        if (control_same_coordinate(square, at)) {
            return (int16_t)i;
        }
        if (i < route->length) {
            square = control_step(square, control_route_step(route, (uint8_t)i));
        }
    }
    return -1;
}
