/*
 * The millisecond clock of every unit, the now_ms every core step function
 * gets. Two implementations of this header, each unit links one:
 *   clock.c         Timer/Counter3 in CTC mode at exactly 1 kHz (prescaler
 *                   8: 2500 counts at 20 MHz), for the control and sensor
 *                   units, which leave Timer3 unused as in 2015;
 *   clock_timer2.c  Timer/Counter2, for the communication unit, whose
 *                   Timer3 is the buzzer's note clock.
 */
#ifndef RONNY_AVR_CLOCK_H
#define RONNY_AVR_CLOCK_H

#include <stdint.h>

/* Starts the clock at 0 ms. f_cpu in Hz: a multiple of 8000 for clock.c,
 * of 128000 for clock_timer2.c. */
void clock_init(uint32_t f_cpu);

/* Milliseconds since clock_init (wraps after 49 days; the cores handle it). */
uint32_t clock_now_ms(void);

#endif /* RONNY_AVR_CLOCK_H */
