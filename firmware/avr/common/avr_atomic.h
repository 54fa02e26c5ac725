/*
 * A section the interrupts cannot enter, for main-loop code that shares a
 * queue with an interrupt handler. Restores the previous interrupt state,
 * so it is also safe inside an interrupt handler.
 *
 *   uint8_t state = avr_atomic_begin();
 *   ... touch the shared queue ...
 *   avr_atomic_end(state);
 */
#ifndef RONNY_AVR_ATOMIC_H
#define RONNY_AVR_ATOMIC_H

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

static inline uint8_t avr_atomic_begin(void)
{
    uint8_t state = SREG;
    cli();
    return state;
}

static inline void avr_atomic_end(uint8_t state)
{
    SREG = state; /* re-enables interrupts only if they were enabled */
}

#endif /* RONNY_AVR_ATOMIC_H */
