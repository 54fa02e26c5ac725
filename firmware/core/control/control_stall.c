/* The wheels driven but not turning; see control_stall.h. */
#include "core/control/control_stall.h"

void control_stall_init(control_stall_watch *watch)
{
    watch->driven = 0;
    watch->still_since_ms = 0;
}

void control_stall_moved(control_stall_watch *watch, uint32_t now_ms)
{
    watch->still_since_ms = now_ms;
}

int control_stall_tick(control_stall_watch *watch, const control_drive *drive, uint32_t now_ms)
{
    const int driven = drive->left.pwm >= CONTROL_STALL_MIN_PWM || drive->right.pwm >= CONTROL_STALL_MIN_PWM;
    if (!driven) {
        watch->driven = 0;
        return 0;
    }
    if (!watch->driven) {
        watch->driven = 1;
        watch->still_since_ms = now_ms;
    }
    return (uint32_t)(now_ms - watch->still_since_ms) >= CONTROL_STALL_MS;
}

control_abort_reason control_stall_reason(const uint16_t sensors_mm[RONNY_IR_COUNT])
{
    for (uint8_t i = 0; i < RONNY_IR_COUNT; ++i) {
        if (sensors_mm[i] == RONNY_IR_BELOW_RANGE) {
            return CONTROL_ABORT_COLLISION;
        }
    }
    return CONTROL_ABORT_STALL;
}
