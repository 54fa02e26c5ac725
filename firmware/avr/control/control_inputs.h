/*
 * Debouncing of the start button and the auto/manual switch: a level
 * counts once it has been read the same CONTROL_INPUT_STABLE_POLLS times in
 * a row (polled every 2 ms tick, so 20 ms). The button reports its press
 * edge once; the switch reports its position whenever it changes.
 */
#ifndef RONNY_CONTROL_INPUTS_H
#define RONNY_CONTROL_INPUTS_H

#include <stdint.h>

#define CONTROL_INPUT_STABLE_POLLS 10u

typedef struct {
    uint8_t level;  /* accepted level */
    uint8_t last;   /* last raw reading */
    uint8_t stable; /* polls the raw reading has been `last` */
} control_debounce;

/* Starts accepted at `level` (the reading at power-on). */
void control_debounce_init(control_debounce *input, uint8_t level);

/* One raw reading. Returns 1 when the accepted level changed. */
uint8_t control_debounce_poll(control_debounce *input, uint8_t raw);

#endif /* RONNY_CONTROL_INPUTS_H */
