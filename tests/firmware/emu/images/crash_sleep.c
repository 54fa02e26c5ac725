/* Test image: enters SLEEP with interrupts disabled, so nothing can ever
 * wake it (a classic mistake before a low-power wait). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <stdint.h>

int main(void)
{
    volatile uint16_t i;
    for (i = 0; i < 2000u; ++i) {
    }
    cli();
    set_sleep_mode(SLEEP_MODE_IDLE);
    sleep_enable();
    sleep_cpu();
    for (;;) {
    }
}
