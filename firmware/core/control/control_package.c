/*
 * The package (seed 5.1.3), in the order of the 2015 code.
 *
 * Grab package, at the start square after Return: turn south, open the
 * claw, drive 400 mm into the start area with it open (a package standing
 * there ends up inside the claw, the rules' autonomous pick-up), stop, start
 * the siren (tune 1), wait, close the claw, turn north and drive back to the
 * start square; then navigate the shortest known way to the goal.
 *
 * Drop package, at the goal's centre: reverse 10 cm so the claw is over
 * the goal's centre, open the claw, stop the siren, reverse 30 cm more to
 * the centre of the square the robot came from (the first square of the
 * way home), close the claw; then End.
 */
#include "control_mission_steps.h"

enum {
    GRAB_TURN_OUT = 0,
    GRAB_OPEN,
    GRAB_DRIVE_OUT,
    GRAB_LOAD,
    GRAB_CLOSE,
    GRAB_TURN_IN,
    GRAB_DRIVE_IN,
    GRAB_FINISHED
};

enum { DROP_FIRST_REVERSE = 0, DROP_OPEN, DROP_SECOND_REVERSE, DROP_CLOSE, DROP_FINISHED };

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
        control_motion_straight(&unit->motion, &unit->drive, CONTROL_SQUARE_MM);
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
    case GRAB_DRIVE_IN:
        control_regulator_restart(&unit->regulator);
        control_motion_straight(&unit->motion, &unit->drive, CONTROL_SQUARE_MM);
        break;
    default:
        mission->position = control_map_start();
        control_report_position(&unit->reporter, mission->position);
        if (!control_flood_fill_to_destination(&unit->flood, &unit->map, mission->position,
                                               mission->goal, &mission->route)) {
            control_steps_enter(unit, CONTROL_MISSION_END, now_ms);
            return;
        }
        control_steps_navigate(unit, CONTROL_MISSION_DROP_PACKAGE, now_ms);
        break;
    }
}

void control_package_grab_enter(control_unit *unit, uint32_t now_ms)
{
    unit->mission.phase = GRAB_TURN_OUT;
    grab_step(unit, now_ms);
}

void control_package_grab_tick(control_unit *unit, uint32_t now_ms)
{
    if (!unit->motion.done) {
        return;
    }
    unit->motion.done = 0;
    ++unit->mission.phase;
    grab_step(unit, now_ms);
}

static void drop_step(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    switch (mission->phase) {
    case DROP_FIRST_REVERSE:
        control_motion_straight(&unit->motion, &unit->drive, -CONTROL_DROP_FIRST_MM);
        break;
    case DROP_OPEN:
        control_steps_claw(unit, CONTROL_CLAW_OPEN_PULSE_US);
        control_report_sound(&unit->reporter, RONNY_SOUND_STOP);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_CLAW_MOVE_MS);
        break;
    case DROP_SECOND_REVERSE:
        control_motion_straight(&unit->motion, &unit->drive, -CONTROL_DROP_SECOND_MM);
        break;
    case DROP_CLOSE:
        /* Clear of the package: closed, the claw is no wider than the body. */
        control_steps_claw(unit, CONTROL_CLAW_CLOSED_PULSE_US);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_CLAW_MOVE_MS);
        break;
    default:
        mission->position =
            control_step(mission->position, control_opposite((control_direction)mission->heading));
        control_report_position(&unit->reporter, mission->position);
        control_steps_enter(unit, CONTROL_MISSION_END, now_ms);
        break;
    }
}

void control_package_drop_enter(control_unit *unit, uint32_t now_ms)
{
    unit->mission.phase = DROP_FIRST_REVERSE;
    drop_step(unit, now_ms);
}

void control_package_drop_tick(control_unit *unit, uint32_t now_ms)
{
    if (!unit->motion.done) {
        return;
    }
    unit->motion.done = 0;
    ++unit->mission.phase;
    drop_step(unit, now_ms);
}
