/*
 * IDLE (waiting for the start button) and DONE (stopped in the start area):
 * the motors halted, nothing to follow.
 */
#include "core/control/mission/mission_handlers.h"

void control_stand_still_enter(control_unit *unit, uint32_t now_ms)
{
    (void)now_ms;
    unit->motion.kind = CONTROL_MOTION_IDLE;
    control_drive_halt(&unit->drive);
}

void control_stand_still_tick(control_unit *unit, uint32_t now_ms)
{
    (void)unit;
    (void)now_ms;
}
