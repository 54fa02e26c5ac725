/*
 * An image with the two kinds of recursion the call-graph check must find:
 * a state's entry that enters the next state itself (enter -> tick ->
 * enter, through direct calls and tail jumps, each function in its own
 * section as in the real images), and a callback that calls back into its
 * caller through a function pointer.
 */
#include <stdint.h>

typedef struct {
    uint8_t state;
    uint8_t phase;
} machine;

static volatile uint8_t input;

__attribute__((noinline)) void enter(machine *m, uint8_t state);

__attribute__((noinline)) void search_tick(machine *m)
{
    if (input) {
        enter(m, (uint8_t)(m->state + 1u));
    }
}

__attribute__((noinline)) void search_enter(machine *m)
{
    m->phase = input;
    search_tick(m);
}

__attribute__((noinline)) void enter(machine *m, uint8_t state)
{
    m->state = state;
    if (state < 7u) {
        search_enter(m);
    }
}

typedef void (*report_fn)(uint8_t);
static report_fn volatile report_hook;

__attribute__((noinline)) void report(uint8_t level)
{
    if (level > 0u && report_hook) {
        report_hook((uint8_t)(level - 1u));
    }
}

__attribute__((noinline)) void on_report(uint8_t level)
{
    input = level;
    report(level);
}

int main(void)
{
    machine m = {0, 0};
    report_hook = on_report;
    enter(&m, 1);
    report(input);
    for (;;) {
    }
}
