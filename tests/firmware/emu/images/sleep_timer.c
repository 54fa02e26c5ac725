/* Test image: sleeps, and wakes every millisecond for Timer1's compare
 * interrupt, whose handler toggles PB0 (a chip that is idle most of the
 * time, as a low-power firmware is). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

ISR(TIMER1_COMPA_vect)
{
    PINB = _BV(PB0); /* writing 1 to PIN toggles the pin */
}

int main(void)
{
    DDRB = _BV(PB0);
    OCR1A = (uint16_t)(F_CPU / 8u / 1000u - 1u); /* 1 ms at clk/8 */
    TCCR1B = _BV(WGM12) | _BV(CS11);             /* CTC, clk/8 */
    TIMSK1 = _BV(OCIE1A);
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();
    for (;;) {
        sleep_mode();
    }
}
