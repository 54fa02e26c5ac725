/* Test image: runs a little, then calls a function pointer that points far
 * past the end of the program (what a corrupted pointer does). */
#include <avr/io.h>
#include <stdint.h>

typedef void (*entry)(void);

int main(void)
{
    volatile uint16_t word_address = 0xF000u; /* byte 0x1E000: erased flash */
    volatile uint16_t i;
    DDRB = 0x01;
    for (i = 0; i < 2000u; ++i) {
        PORTB ^= 0x01;
    }
    ((entry)(uintptr_t)word_address)();
    for (;;) {
    }
}
