/*
 * Enter maze: from the start area, north across the start tape to the
 * centre of the start square, then Search. The tape is the reference: the
 * robot stops CONTROL_ENTER_AFTER_TAPE_MM past it (the tape sensor sits at
 * the axle); should the tape be missed it stops after CONTROL_ENTER_MAX_MM.
 */
#include "core/control/mission/mission_handlers.h"
#include "core/control/mission/mission_steps.h"

void control_enter_maze_enter(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    unit->mission.phase = CONTROL_PHASE_DRIVING;
    control_regulator_restart(&unit->regulator);
    control_motion_straight(&unit->motion, &unit->drive, CONTROL_ENTER_MAX_MM, CONTROL_SPEED_ENTER);
}

void control_enter_maze_tape(control_unit *unit)
{
    if (unit->motion.kind != CONTROL_MOTION_STRAIGHT) {
        return;
    }
    int32_t target = control_motion_travelled(&unit->motion) + CONTROL_ENTER_AFTER_TAPE_MM;
    if (target < unit->motion.target) {
        unit->motion.target = target;
    }
}

void control_enter_maze_tick(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    if (!control_steps_motion_finished(unit)) {
        return;
    }
    control_mission *mission = &unit->mission;
    mission->position = control_map_start();
    control_report_position(&unit->reporter, mission->position);
    control_mission_request(unit, CONTROL_MISSION_SEARCH);
}
