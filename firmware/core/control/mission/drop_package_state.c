/*
 * Drop package (2015 system section 4.1), in the order of the 2015 code, at
 * the goal's centre: reverse 10 cm so the claw is over the goal's centre,
 * open the claw, stop the siren, reverse 30 cm more to the centre of the
 * square the robot came from (the first square of the way home), close the
 * claw; then End.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

enum { DROP_FIRST_REVERSE = 0, DROP_OPEN, DROP_SECOND_REVERSE, DROP_CLOSE, DROP_FINISHED };

static void drop_step(control_unit *unit, uint32_t now_ms)
{
    control_mission *mission = &unit->mission;
    switch (mission->phase) {
    case DROP_FIRST_REVERSE:
        control_motion_straight(&unit->motion, &unit->drive, -CONTROL_DROP_FIRST_MM,
                                CONTROL_SPEED_STRAIGHT);
        break;
    case DROP_OPEN:
        control_steps_claw(unit, CONTROL_CLAW_OPEN_PULSE_US);
        control_report_sound(&unit->reporter, RONNY_SOUND_STOP);
        control_motion_wait(&unit->motion, &unit->drive, now_ms, CONTROL_CLAW_MOVE_MS);
        break;
    case DROP_SECOND_REVERSE:
        control_motion_straight(&unit->motion, &unit->drive, -CONTROL_DROP_SECOND_MM,
                                CONTROL_SPEED_STRAIGHT);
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
        control_mission_request(unit, CONTROL_MISSION_END);
        break;
    }
}

void control_drop_package_enter(control_unit *unit, uint32_t now_ms)
{
    unit->mission.phase = DROP_FIRST_REVERSE;
    drop_step(unit, now_ms);
}

void control_drop_package_tick(control_unit *unit, uint32_t now_ms)
{
    if (control_steps_motion_finished(unit)) {
        ++unit->mission.phase;
        drop_step(unit, now_ms);
    }
}
