/* Debouncing of the button and the switch; see control_debounce.h. */
#include "core/control/control_debounce.h"

void control_debounce_init(control_debounce *input, uint8_t level)
{
    input->level = level ? 1u : 0u;
    input->last = input->level;
    input->stable = CONTROL_INPUT_STABLE_POLLS;
}

uint8_t control_debounce_poll(control_debounce *input, uint8_t raw)
{
    raw = raw ? 1u : 0u;
    if (raw != input->last) {
        input->last = raw;
        input->stable = 1;
        return 0;
    }
    if (input->stable < CONTROL_INPUT_STABLE_POLLS) {
        ++input->stable;
    }
    if (input->stable >= CONTROL_INPUT_STABLE_POLLS && input->level != raw) {
        input->level = raw;
        return 1;
    }
    return 0;
}
