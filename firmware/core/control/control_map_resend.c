/* The map sent again at the end of a mission; see control_map_resend.h. */
#include "core/control/control_map_resend.h"

#define FIRST_INSIDE 1u
#define LAST_INSIDE (CONTROL_MAP_SIZE - 2u)

void control_map_resend_init(control_map_resend *resend)
{
    resend->active = 0;
    resend->next.x = FIRST_INSIDE;
    resend->next.y = FIRST_INSIDE;
    resend->due_ms = 0;
}

void control_map_resend_start(control_map_resend *resend, uint32_t now_ms)
{
    control_map_resend_init(resend);
    resend->active = 1;
    resend->due_ms = now_ms;
}

static void step_past(control_map_resend *resend)
{
    if (++resend->next.y > LAST_INSIDE) {
        resend->next.y = FIRST_INSIDE;
        ++resend->next.x;
    }
}

/* A square the live reports told the PC about. The start area is WALL only
 * so that exploration never heads there; it was never reported. */
static int reported(const control_map *map, control_coordinate at)
{
    return control_map_get(map, at) != CONTROL_CELL_UNMAPPED &&
           !control_same_coordinate(at, control_map_start_area());
}

/* Moves `next` on to the next reported square (row by row); 0 past the last. */
static int find_reported(control_map_resend *resend, const control_map *map)
{
    while (resend->next.x <= LAST_INSIDE) {
        if (reported(map, resend->next)) {
            return 1;
        }
        step_past(resend);
    }
    return 0;
}

void control_map_resend_tick(control_map_resend *resend, const control_map *map,
                             const control_coordinate *goal, control_reporter *reporter,
                             uint32_t now_ms)
{
    if (!resend->active || (int32_t)(now_ms - resend->due_ms) < 0) {
        return;
    }
    resend->due_ms = now_ms + CONTROL_RESEND_PERIOD_MS;
    if (!find_reported(resend, map)) {
        resend->active = 0;
        if (goal) {
            control_report_goal(reporter, *goal);
        }
        return;
    }
    int wall = control_map_get(map, resend->next) == CONTROL_CELL_WALL;
    if (control_report_square(reporter, resend->next, wall)) {
        step_past(resend);
    }
}
