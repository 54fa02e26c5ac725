/*
 * The control unit's map (2015 system section 5): a 33 x 33 matrix of
 * squares, each UNMAPPED, NOT_WALL (drivable, visited) or WALL. The border
 * ring is WALL from the start so that no search or flood fill can leave the
 * matrix. The start square is (16,16); the start area just south of it lies
 * outside the maze and is kept WALL so that exploration never heads there.
 */
#ifndef CONTROL_MAP_H
#define CONTROL_MAP_H

#include <stdint.h>

#include "core/control/control_compass.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_MAP_SIZE 33u
#define CONTROL_START_X 16u
#define CONTROL_START_Y 16u

typedef enum {
    CONTROL_CELL_UNMAPPED = 0,
    CONTROL_CELL_NOT_WALL = 1,
    CONTROL_CELL_WALL = 2
} control_cell;

typedef struct {
    uint8_t cells[CONTROL_MAP_SIZE][CONTROL_MAP_SIZE]; /* control_cell */
} control_map;

/* All UNMAPPED, border ring and start area WALL. */
void control_map_init(control_map *map);

control_coordinate control_map_start(void);

/* The square south of the start square: the start area outside the maze. */
control_coordinate control_map_start_area(void);

/* WALL for a coordinate outside the matrix. */
control_cell control_map_get(const control_map *map, control_coordinate at);

/* Marks a square visited. Returns 1 when that is news (it was not NOT_WALL). */
int control_map_mark_drivable(control_map *map, control_coordinate at);

/* Marks a square as a wall unless it is already known drivable (a square
 * the robot stood on cannot be a wall; a misreading must not erase it).
 * Returns 1 when that is news. */
int control_map_mark_wall(control_map *map, control_coordinate at);

/* 1 for a coordinate inside the matrix and off the border ring. */
int control_map_inside(control_coordinate at);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MAP_H */
