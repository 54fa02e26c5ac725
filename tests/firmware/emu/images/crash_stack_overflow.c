/* Test image: a recursion without end, so the stack grows down through
 * the free RAM into .bss (what an unbounded recursion does). */
#include <stdint.h>

volatile uint8_t depth_seen;

static uint8_t descend(uint8_t depth)
{
    volatile uint8_t frame[8];
    frame[0] = depth;
    depth_seen = depth;
    return (uint8_t)(descend((uint8_t)(depth + 1u)) + frame[0]);
}

int main(void)
{
    return descend(0);
}
