/*
 * A route: the compass directions to drive, one per square, from where the
 * robot stands to a target (2015 system section 5: "a list of compass
 * directions").
 * Four directions fit in a byte, so a route costs 64 bytes of RAM.
 */
#ifndef CONTROL_ROUTE_H
#define CONTROL_ROUTE_H

#include <stdint.h>

#include "core/control/control_compass.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Flood-fill distances are bytes with 255 meaning "not reached", so no
 * route is longer than 254 squares. */
#define CONTROL_ROUTE_CAPACITY 254u

typedef struct {
    uint8_t length;                                 /* squares to drive */
    uint8_t packed[(CONTROL_ROUTE_CAPACITY + 3u) / 4u]; /* 2 bits per step */
} control_route;

void control_route_clear(control_route *route);

/* Direction of step `index` (0 = the first); CONTROL_NORTH past the end. */
control_direction control_route_step(const control_route *route, uint8_t index);

/* Writes step `index` (must be below CONTROL_ROUTE_CAPACITY). */
void control_route_set_step(control_route *route, uint8_t index, control_direction direction);

/* Appends a step. Returns 0 when the route is full. */
int control_route_append(control_route *route, control_direction direction);

/* Puts a step before the first. Returns 0 when the route is full. */
int control_route_prepend(control_route *route, control_direction direction);

/* Removes and returns the last step; the route must not be empty. */
control_direction control_route_pop(control_route *route);

/* The square reached after the first `count` steps from `from`
 * (count is clamped to the route length). */
control_coordinate control_route_square(const control_route *route, control_coordinate from,
                                        uint8_t count);

/* Index i such that the square after i steps from `from` is `at`
 * (0 = `from` itself); -1 when the route does not pass `at`. */
int16_t control_route_index_of(const control_route *route, control_coordinate from,
                               control_coordinate at);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_ROUTE_H */
