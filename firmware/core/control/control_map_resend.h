/*
 * At the end of a mission the control unit sends the whole map to the PC
 * again, as the 2015 code did, so a station that connected late (or lost
 * messages on the way) still gets it: every WALL (0x34) and NOT_WALL (0x33)
 * square of rows and columns 1..31 (the border ring is wall by definition,
 * and the start area is left out: it is WALL only to keep the search out),
 * one every CONTROL_RESEND_PERIOD_MS, each tried again until the bus takes
 * it, then the goal (0x35; 2015 sent it as a plain 0x33). It runs in the
 * background of control_tick while the robot stands in the start area.
 */
#ifndef CONTROL_MAP_RESEND_H
#define CONTROL_MAP_RESEND_H

#include <stdint.h>

#include "core/control/control_map.h"
#include "core/control/control_reports.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 2015 spaced its 0x30/0x33 pairs 10 ms apart: 100 frames a second is far
 * below what the bus and the 115200-baud link carry. */
#define CONTROL_RESEND_PERIOD_MS 10u

typedef struct {
    uint8_t active;
    control_coordinate next; /* the next square to look at */
    uint32_t due_ms;
} control_map_resend;

void control_map_resend_init(control_map_resend *resend);

/* Begins a resend at now_ms (the first square goes at once). */
void control_map_resend_start(control_map_resend *resend, uint32_t now_ms);

/* One 500 Hz tick: sends the next square when due; ends with the goal
 * when goal is not NULL. */
void control_map_resend_tick(control_map_resend *resend, const control_map *map,
                             const control_coordinate *goal, control_reporter *reporter,
                             uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_MAP_RESEND_H */
