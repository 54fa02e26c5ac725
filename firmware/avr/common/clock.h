/*
 * The millisecond clock of every unit: Timer/Counter3 in CTC mode at
 * exactly 1 kHz (prescaler 8: 2500 counts at 20 MHz, 2304 at 18.432 MHz).
 * Timer3 has no pins in use on the board, so timers 0-2 stay free for the
 * units' PWM. This is the now_ms every core step function gets.
 */
#ifndef RONNY_AVR_CLOCK_H
#define RONNY_AVR_CLOCK_H

#include <stdint.h>

/* Starts the clock at 0 ms. f_cpu in Hz, a multiple of 8000. */
void clock_init(uint32_t f_cpu);

/* Milliseconds since clock_init (wraps after 49 days; the cores handle it). */
uint32_t clock_now_ms(void);

#endif /* RONNY_AVR_CLOCK_H */
