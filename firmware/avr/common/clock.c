/* The millisecond clock on Timer/Counter3 (clock.h). */
#include "avr/common/clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"

#define CLOCK_PRESCALER 8u
#define CLOCK_TICKS_PER_SECOND 1000u

static volatile uint32_t milliseconds;

ISR(TIMER3_COMPA_vect)
{
    milliseconds++;
}

void clock_init(uint32_t f_cpu)
{
    uint8_t state = avr_atomic_begin();
    milliseconds = 0;
    TCCR3A = 0;
    TCCR3B = 0;
    TCNT3 = 0;
    OCR3A = (uint16_t)(f_cpu / CLOCK_PRESCALER / CLOCK_TICKS_PER_SECOND - 1u);
    TIMSK3 = (uint8_t)(1u << OCIE3A);
    TCCR3B = (uint8_t)((1u << WGM32) | (1u << CS31)); /* CTC on OCR3A, clk/8 */
    avr_atomic_end(state);
}

uint32_t clock_now_ms(void)
{
    return avr_atomic_read_u32(&milliseconds);
}
