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

/* Reads a counter an interrupt increments and sets it back to 0, as one step. */
static inline uint16_t avr_atomic_take_count(volatile uint16_t *count)
{
    uint8_t state = avr_atomic_begin();
    uint16_t value = *count;
    *count = 0;
    avr_atomic_end(state);
    return value;
}

/* Reads a 32-bit value an interrupt writes. */
static inline uint32_t avr_atomic_read_u32(const volatile uint32_t *value)
{
    uint8_t state = avr_atomic_begin();
    uint32_t copy = *value;
    avr_atomic_end(state);
    return copy;
}

#endif /* RONNY_AVR_ATOMIC_H */
