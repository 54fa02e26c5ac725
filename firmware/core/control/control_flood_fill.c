/*
 * Breadth-first flood fills over the map (2015 system section 5): the wavefront grows
 * one square per distance step from the origin; each variant differs only
 * in which squares it may enter and where it stops. See control_flood_fill.h.
 */
#include "core/control/control_flood_fill.h"

typedef enum {
    FILL_TO_DESTINATION, /* enter NOT_WALL; stop at the destination */
    FILL_TO_UNMAPPED,    /* enter NOT_WALL and UNMAPPED; stop at UNMAPPED */
    FILL_HOME_OPTIMISTIC /* enter anything but WALL; stop at the start */
} fill_kind;

typedef struct {
    uint16_t head;
    uint16_t count;
} wavefront;

static const control_direction kFillOrder[CONTROL_DIRECTION_COUNT] = {
    CONTROL_NORTH, CONTROL_EAST, CONTROL_SOUTH, CONTROL_WEST};

static uint16_t cell_index(control_coordinate at)
{
    return (uint16_t)(at.x * CONTROL_MAP_SIZE + at.y);
}

static control_coordinate cell_at(uint16_t index)
{
    control_coordinate at = {(uint8_t)(index / CONTROL_MAP_SIZE),
                             (uint8_t)(index % CONTROL_MAP_SIZE)};
    return at;
}

static void reset_distances(control_flood_fill *ff)
{
    for (uint8_t x = 0; x < CONTROL_MAP_SIZE; ++x) {
        for (uint8_t y = 0; y < CONTROL_MAP_SIZE; ++y) {
            ff->distance[x][y] = CONTROL_FF_UNREACHED;
        }
    }
}

static int may_enter(fill_kind kind, control_cell cell)
{
    switch (kind) {
    case FILL_TO_DESTINATION:
        return cell == CONTROL_CELL_NOT_WALL;
    case FILL_TO_UNMAPPED:
        return cell == CONTROL_CELL_NOT_WALL || cell == CONTROL_CELL_UNMAPPED;
    case FILL_HOME_OPTIMISTIC:
        return cell != CONTROL_CELL_WALL;
    }
    return 0;
}

static int is_target(fill_kind kind, const control_map *map, control_coordinate at,
                     control_coordinate destination)
{
    if (kind == FILL_TO_UNMAPPED) {
        return control_map_get(map, at) == CONTROL_CELL_UNMAPPED;
    }
    return control_same_coordinate(at, destination);
}

/* A square the wavefront reached is expanded further unless it is an
 * unexplored square of to_unmapped (a target, never a way through). */
static int expands(fill_kind kind, control_cell cell)
{
    return !(kind == FILL_TO_UNMAPPED && cell == CONTROL_CELL_UNMAPPED);
}

static int push(control_flood_fill *ff, wavefront *front, control_coordinate at,
                uint8_t distance)
{
    if (front->count >= CONTROL_FF_QUEUE_CAPACITY) {
        return 0;
    }
    ff->distance[at.x][at.y] = distance;
    ff->queue[(front->head + front->count) % CONTROL_FF_QUEUE_CAPACITY] = cell_index(at);
    ++front->count;
    return 1;
}

static control_coordinate pop(control_flood_fill *ff, wavefront *front)
{
    control_coordinate at = cell_at(ff->queue[front->head]);
    front->head = (uint16_t)((front->head + 1u) % CONTROL_FF_QUEUE_CAPACITY);
    --front->count;
    return at;
}

/* Pushes the neighbours the fill may enter; 0 when the queue ran out. */
static int grow(control_flood_fill *ff, wavefront *front, const control_map *map,
                fill_kind kind, control_coordinate from)
{
    uint8_t next = (uint8_t)(ff->distance[from.x][from.y] + 1u);
    for (uint8_t i = 0; i < CONTROL_DIRECTION_COUNT; ++i) {
        control_coordinate to = control_step(from, kFillOrder[i]);
        if (to.x >= CONTROL_MAP_SIZE || to.y >= CONTROL_MAP_SIZE) {
            continue;
        }
        if (ff->distance[to.x][to.y] != CONTROL_FF_UNREACHED ||
            !may_enter(kind, control_map_get(map, to))) {
            continue;
        }
        if (!push(ff, front, to, next)) {
            return 0;
        }
    }
    return 1;
}

static int fill(control_flood_fill *ff, const control_map *map, fill_kind kind,
                control_coordinate origin, control_coordinate destination,
                control_coordinate *found, control_route *route)
{
    wavefront front = {0, 0};
    control_route_clear(route);
    reset_distances(ff);
    if (origin.x >= CONTROL_MAP_SIZE || origin.y >= CONTROL_MAP_SIZE) {
        return 0;
    }
    push(ff, &front, origin, 0);
    while (front.count > 0u) {
        control_coordinate at = pop(ff, &front);
        if (is_target(kind, map, at, destination)) {
            if (found) {
                *found = at;
            }
            return control_flood_route(ff, at, route);
        }
        uint8_t distance = ff->distance[at.x][at.y];
        if (distance >= CONTROL_ROUTE_CAPACITY ||
            !expands(kind, control_map_get(map, at))) {
            continue;
        }
        if (!grow(ff, &front, map, kind, at)) {
            return 0;
        }
    }
    return 0;
}

int control_flood_fill_to_destination(control_flood_fill *ff, const control_map *map,
                                      control_coordinate origin, control_coordinate destination,
                                      control_route *route)
{
    return fill(ff, map, FILL_TO_DESTINATION, origin, destination, 0, route);
}

int control_flood_fill_to_unmapped(control_flood_fill *ff, const control_map *map,
                                   control_coordinate origin, control_coordinate *found,
                                   control_route *route)
{
    return fill(ff, map, FILL_TO_UNMAPPED, origin, origin, found, route);
}

int control_flood_fill_home_optimistic(control_flood_fill *ff, const control_map *map,
                                       control_coordinate origin, control_route *route)
{
    return fill(ff, map, FILL_HOME_OPTIMISTIC, origin, control_map_start(), 0, route);
}

/* The neighbour of `at` one closer to the origin in `direction` of travel:
 * the square we would come from when driving `direction` into `at`. */
static int comes_from(const control_flood_fill *ff, control_coordinate at,
                      control_direction direction, uint8_t distance,
                      control_coordinate *previous)
{
    control_coordinate from = control_step(at, control_opposite(direction));
    if (from.x >= CONTROL_MAP_SIZE || from.y >= CONTROL_MAP_SIZE ||
        ff->distance[from.x][from.y] != distance) {
        return 0;
    }
    *previous = from;
    return 1;
}

int control_flood_route(const control_flood_fill *ff, control_coordinate target,
                        control_route *route)
{
    control_route_clear(route);
    if (target.x >= CONTROL_MAP_SIZE || target.y >= CONTROL_MAP_SIZE) {
        return 0;
    }
    uint8_t length = ff->distance[target.x][target.y];
    if (length == CONTROL_FF_UNREACHED || length > CONTROL_ROUTE_CAPACITY) {
        return 0;
    }
    route->length = length;
    control_coordinate at = target;
    for (uint8_t step = length; step > 0u; --step) {
        uint8_t index = (uint8_t)(step - 1u);
        control_coordinate previous = at;
        int chosen = 0;
        if (step < length) {
            /* Straight ahead: the same direction as the step after this one. */
            control_direction straight = control_route_step(route, step);
            if (comes_from(ff, at, straight, index, &previous)) {
                control_route_set_step(route, index, straight);
                chosen = 1;
            }
        }
        for (uint8_t i = 0; !chosen && i < CONTROL_DIRECTION_COUNT; ++i) {
            if (comes_from(ff, at, kFillOrder[i], index, &previous)) {
                control_route_set_step(route, index, kFillOrder[i]);
                chosen = 1;
            }
        }
        if (!chosen) {
            control_route_clear(route);
            return 0;
        }
        at = previous;
    }
    return 1;
}
