/* Test image: runs a little, then calls through a null function pointer
 * (an uninitialised callback), which lands on the reset vector. */
#include <avr/io.h>
#include <stdint.h>

typedef void (*callback)(void);

int main(void)
{
    volatile callback handler = 0;
    volatile uint16_t i;
    for (i = 0; i < 2000u; ++i) {
    }
    handler();
    for (;;) {
    }
}
