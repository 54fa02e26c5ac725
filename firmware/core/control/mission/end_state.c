/*
 * End: the shortest known way to the start square, then south into the
 * start area (fully across the start tape) and stop; the fanfare (tune 2)
 * plays and the whole map goes to the PC once more (control_map_resend.h),
 * as in 2015. Also where Search ends when nothing is left to explore
 * without the goal being found.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

enum { END_HOMEWARD = 0, END_TURN_OUT, END_DRIVE_OUT, END_STOPPED };

/* The shortest known way home, ending with the step south into the start
 * area: navigate drives it like any known square (a corner before it on
 * the move, no stop at the start square). */
static int route_home(control_unit *unit)
{
    control_mission *mission = &unit->mission;
    if (control_same_coordinate(mission->position, control_map_start())) {
        control_route_clear(&mission->route);
    } else if (!control_flood_fill_to_destination(&unit->flood, &unit->map, mission->position,
                                                  control_map_start(), &mission->route)) {
        return 0;
    }
    return control_route_append(&mission->route, CONTROL_SOUTH);
}

static void stop_home(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    mission->phase = END_STOPPED;
    if (!control_same_coordinate(mission->position, control_map_start_area())) {
        mission->position = control_map_start_area();
        control_report_position(&unit->reporter, mission->position);
    }
    control_drive_halt(&unit->drive);
    control_report_sound(&unit->reporter, RONNY_SOUND_TUNE_FANFARE);
    control_map_resend_start(&unit->resend, now_ms);
    control_mission_request(unit, CONTROL_MISSION_DONE);
}

static void end_step(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    switch (mission->phase) {
    case END_HOMEWARD:
        if (control_same_coordinate(mission->position, control_map_start_area())) {
            stop_home(unit, now_ms); /* navigate is back: home */
            return;
        }
        if (route_home(unit)) {
            control_mission_navigate(unit, CONTROL_MISSION_END);
            return;
        }
        /* No known way: south from here and stop, as far as it goes. */
        mission->phase = END_TURN_OUT;
        control_steps_face(unit, CONTROL_SOUTH);
        break;
    case END_TURN_OUT:
        mission->phase = END_DRIVE_OUT;
        control_motion_straight(&unit->motion, &unit->drive, CONTROL_SQUARE_MM,
                                CONTROL_SPEED_STRAIGHT);
        break;
    default:
        stop_home(unit, now_ms);
        break;
    }
}

void control_end_enter(control_unit *unit, uint32_t now_ms)
{
    end_step(unit, now_ms);
}

void control_end_tick(control_unit *unit, uint32_t now_ms)
{
    if (!control_steps_motion_finished(unit)) {
        return;
    }
    end_step(unit, now_ms);
}
