/* The 33 x 33 map; see control_map.h. */
#include "core/control/control_map.h"

static int on_border(uint8_t x, uint8_t y)
{
    return x == 0u || y == 0u || x == CONTROL_MAP_SIZE - 1u || y == CONTROL_MAP_SIZE - 1u;
}

void control_map_init(control_map *map)
{
    for (uint8_t x = 0; x < CONTROL_MAP_SIZE; ++x) {
        for (uint8_t y = 0; y < CONTROL_MAP_SIZE; ++y) {
            map->cells[x][y] = on_border(x, y) ? CONTROL_CELL_WALL : CONTROL_CELL_UNMAPPED;
        }
    }
    control_coordinate area = control_map_start_area();
    map->cells[area.x][area.y] = CONTROL_CELL_WALL;
}

control_coordinate control_map_start(void)
{
    control_coordinate start = {CONTROL_START_X, CONTROL_START_Y};
    return start;
}

control_coordinate control_map_start_area(void)
{
    return control_step(control_map_start(), CONTROL_SOUTH);
}

int control_map_inside(control_coordinate at)
{
    return at.x < CONTROL_MAP_SIZE && at.y < CONTROL_MAP_SIZE && !on_border(at.x, at.y);
}

control_cell control_map_get(const control_map *map, control_coordinate at)
{
    if (at.x >= CONTROL_MAP_SIZE || at.y >= CONTROL_MAP_SIZE) {
        return CONTROL_CELL_WALL;
    }
    return (control_cell)map->cells[at.x][at.y];
}

int control_map_mark_drivable(control_map *map, control_coordinate at)
{
    if (!control_map_inside(at) || map->cells[at.x][at.y] == CONTROL_CELL_NOT_WALL) {
        return 0;
    }
    map->cells[at.x][at.y] = CONTROL_CELL_NOT_WALL;
    return 1;
}

int control_map_mark_wall(control_map *map, control_coordinate at)
{
    if (!control_map_inside(at) || map->cells[at.x][at.y] != CONTROL_CELL_UNMAPPED) {
        return 0;
    }
    map->cells[at.x][at.y] = CONTROL_CELL_WALL;
    return 1;
}
