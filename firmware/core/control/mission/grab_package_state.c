/*
 * Grab package (2015 system section 4.1), in the order of the 2015 code, at
 * the start square after Return: turn south, open the claw, drive 400 mm
 * into the start area with it open (a package standing there ends up inside
 * the claw, the rules' autonomous pick-up), stop, start the siren (tune 1),
 * wait, close the claw, turn north; then navigate the shortest known way to
 * the goal, from the start area through the start square.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

enum {
    GRAB_TURN_OUT = 0,
    GRAB_OPEN,
    GRAB_DRIVE_OUT,
    GRAB_LOAD,
    GRAB_CLOSE,
    GRAB_TURN_IN,
    GRAB_FINISHED
};

static void grab_step(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    switch (mission->phase) {
    case GRAB_TURN_OUT:
        control_steps_face(unit, CONTROL_SOUTH);
        break;
    case GRAB_OPEN:
        control_steps_claw(unit, CONTROL_CLAW_OPEN_PULSE_US);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_CLAW_MOVE_MS);
        break;
    case GRAB_DRIVE_OUT:
        control_motion_straight(&unit->motion, &unit->drive, CONTROL_SQUARE_MM,
                                CONTROL_SPEED_STRAIGHT);
        break;
    case GRAB_LOAD:
        control_report_sound(&unit->reporter, RONNY_SOUND_TUNE_SIREN);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_GRAB_LOAD_MS);
        break;
    case GRAB_CLOSE:
        control_steps_claw(unit, CONTROL_CLAW_CLOSED_PULSE_US);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_CLAW_MOVE_MS);
        break;
    case GRAB_TURN_IN:
        control_steps_face(unit, CONTROL_NORTH);
        break;
    default:
        /* The way back in to the start square is the route's first step:
         * driven like any known square, it rolls on into the route (or
         * takes its first corner on the move) instead of stopping there. */
        mission->position = control_map_start_area();
        if (!control_flood_fill_to_destination(&unit->flood, &unit->map, control_map_start(),
                                               mission->goal, &mission->route) ||
            !control_route_prepend(&mission->route, CONTROL_NORTH)) {
            control_mission_request(unit, CONTROL_MISSION_END); /* already home */
            return;
        }
        control_regulator_restart(&unit->regulator);
        control_mission_navigate(unit, CONTROL_MISSION_DROP_PACKAGE);
        break;
    }
}

void control_grab_package_enter(control_unit *unit, uint32_t now_ms)
{
    unit->mission.phase = GRAB_TURN_OUT;
    grab_step(unit, now_ms);
}

void control_grab_package_tick(control_unit *unit, uint32_t now_ms)
{
    if (control_steps_motion_finished(unit)) {
        ++unit->mission.phase;
        grab_step(unit, now_ms);
    }
}
