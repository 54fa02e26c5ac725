/* The start button's presses; see control_start_watch.h. */
#include "core/control/control_start_watch.h"

void control_start_watch_init(control_start_watch *watch)
{
    control_debounce_init(&watch->button, 0u);
}

uint8_t control_start_watch_poll(control_start_watch *watch, uint8_t pressed)
{
    return control_debounce_poll(&watch->button, pressed) && watch->button.level;
}
