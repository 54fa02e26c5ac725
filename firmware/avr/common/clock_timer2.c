/*
 * The millisecond clock (clock.h) on Timer/Counter2, for the communication
 * unit, whose Timer3 times the buzzer's notes as on the 2015 board: CTC at
 * clk/128, OCR2A 143, exactly 1 kHz at 18.432 MHz. The other units use
 * Timer3 (clock.c).
 */
#include "avr/common/clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"

#define CLOCK_PRESCALER 128u
#define CLOCK_TICKS_PER_SECOND 1000u

static volatile uint32_t milliseconds;

ISR(TIMER2_COMPA_vect)
{
    milliseconds++;
}

void clock_init(uint32_t f_cpu)
{
    uint8_t state = avr_atomic_begin();
    milliseconds = 0;
    TCCR2A = (uint8_t)(1u << WGM21); /* CTC on OCR2A */
    TCCR2B = 0;
    TCNT2 = 0;
    OCR2A = (uint8_t)(f_cpu / CLOCK_PRESCALER / CLOCK_TICKS_PER_SECOND - 1u);
    TIMSK2 = (uint8_t)(1u << OCIE2A);
    TCCR2B = (uint8_t)((1u << CS22) | (1u << CS20)); /* clk/128 */
    avr_atomic_end(state);
}

uint32_t clock_now_ms(void)
{
    return avr_atomic_read_u32(&milliseconds);
}
