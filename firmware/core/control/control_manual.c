/* Manual driving from PC commands with the dead-man stop; see control_manual.h. */
#include "core/control/control_manual.h"

#include "protocol/ronny_protocol.h"

void control_manual_init(control_manual *manual)
{
    manual->driving = 0;
    manual->last_command_ms = 0;
}

int control_manual_command(control_manual *manual, control_drive *drive, uint8_t header,
                           uint32_t now_ms)
{
    control_drive_pattern pattern;
    uint8_t speed = CONTROL_MANUAL_SPEED;
    switch (header) {
    case RONNY_HDR_DRIVE_FORWARD:
        pattern = CONTROL_PATTERN_FORWARD;
        break;
    case RONNY_HDR_DRIVE_BACKWARD:
        pattern = CONTROL_PATTERN_BACKWARD;
        break;
    case RONNY_HDR_TURN_RIGHT:
        pattern = CONTROL_PATTERN_ROTATE_RIGHT;
        speed = CONTROL_MANUAL_ROTATE_SPEED;
        break;
    case RONNY_HDR_TURN_LEFT:
        pattern = CONTROL_PATTERN_ROTATE_LEFT;
        speed = CONTROL_MANUAL_ROTATE_SPEED;
        break;
    case RONNY_HDR_DRIVE_FORWARD_RIGHT:
        pattern = CONTROL_PATTERN_FORWARD_RIGHT;
        break;
    case RONNY_HDR_DRIVE_FORWARD_LEFT:
        pattern = CONTROL_PATTERN_FORWARD_LEFT;
        break;
    case RONNY_HDR_STOP:
        /* The operator's stop: the dead-man's brake now, not 150 ms later. */
        if (manual->driving) {
            control_drive_brake(drive);
            manual->driving = 0;
        }
        manual->last_command_ms = now_ms;
        return 1;
    default:
        return 0;
    }
    /* Manual driving is the operator's: no wall regulator. */
    control_drive_request(drive, pattern, speed, 0);
    manual->driving = 1;
    manual->last_command_ms = now_ms;
    return 1;
}

void control_manual_tick(control_manual *manual, control_drive *drive, uint32_t now_ms)
{
    if (manual->driving && now_ms - manual->last_command_ms >= CONTROL_MANUAL_DEADMAN_MS) {
        /* Cutting the PWM alone would let the robot coast on the motors'
         * lag for over 200 ms: brake actively. */
        control_drive_brake(drive);
        manual->driving = 0;
    }
}
