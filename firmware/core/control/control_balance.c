/* Motor balance learning; see control_balance.h. */
#include "core/control/control_balance.h"

#define LIMIT_256 ((int32_t)CONTROL_BALANCE_LIMIT * 256)

void control_balance_learn(control_drive *drive, const control_regulator *regulator)
{
    int learning = drive->pattern == CONTROL_PATTERN_FORWARD && drive->regulated &&
                   drive->current_speed >= CONTROL_BALANCE_MIN_SPEED &&
                   regulator->usable_sides == (CONTROL_SIDE_LEFT | CONTROL_SIDE_RIGHT);
    if (!learning) {
        return;
    }
    int32_t u = control_regulator_output(regulator, drive->current_speed);
    int32_t learned = drive->learned_trim_256 - u * CONTROL_BALANCE_LEARN_PER_PWM;
    if (learned > LIMIT_256) {
        learned = LIMIT_256;
    } else if (learned < -LIMIT_256) {
        learned = -LIMIT_256;
    }
    drive->learned_trim_256 = (int16_t)learned;
}
