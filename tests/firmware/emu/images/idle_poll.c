/* Test image: waits as the robot's images do, polling RAM in its main loop
 * (no SLEEP): Timer1's compare interrupt sets a flag every millisecond,
 * the loop sees it, toggles PB0 and counts; with POLL_THE_TIMER the loop
 * polls Timer1's flag register itself instead (an I/O register, which
 * the peripherals answer). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

static volatile uint8_t tick;
static uint16_t toggles;

ISR(TIMER1_COMPA_vect)
{
    tick = 1;
}

int main(void)
{
    DDRB = _BV(PB0);
    OCR1A = (uint16_t)(F_CPU / 8u / 1000u - 1u); /* 1 ms at clk/8 */
    TCCR1B = _BV(WGM12) | _BV(CS11);             /* CTC, clk/8 */
#ifdef POLL_THE_TIMER
    for (;;) {
        if (TIFR1 & _BV(OCF1A)) {
            TIFR1 = _BV(OCF1A);
            PINB = _BV(PB0);
            ++toggles;
        }
    }
#else
    TIMSK1 = _BV(OCIE1A);
    sei();
    for (;;) {
        if (tick) {
            tick = 0;
            PINB = _BV(PB0); /* writing 1 to PIN toggles the pin */
            ++toggles;
        }
    }
#endif
}
