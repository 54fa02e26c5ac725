/*
 * Debouncing of the control unit's two inputs, the start button and the
 * auto/manual switch: a level counts once it has been read the same
 * CONTROL_INPUT_STABLE_POLLS times in a row (polled every 2 ms tick, so
 * 20 ms). The chip's main loop polls the switch with it; the start
 * button's readings go to the core (control_start_button_reading), which
 * debounces them with it too.
 */
#ifndef CONTROL_DEBOUNCE_H
#define CONTROL_DEBOUNCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_INPUT_STABLE_POLLS 10u

typedef struct {
    uint8_t level;  /* accepted level */
    uint8_t last;   /* last raw reading */
    uint8_t stable; /* polls the raw reading has been `last` */
} control_debounce;

/* Starts accepted at `level`. */
void control_debounce_init(control_debounce *input, uint8_t level);

/* One raw reading. Returns 1 when the accepted level changed. */
uint8_t control_debounce_poll(control_debounce *input, uint8_t raw);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_DEBOUNCE_H */
