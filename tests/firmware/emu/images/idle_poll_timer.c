/* Test image: idle_poll.c with the loop polling Timer1's flag register. */
#define POLL_THE_TIMER
#include "tests/firmware/emu/images/idle_poll.c"
