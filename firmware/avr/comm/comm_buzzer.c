#include "avr/comm/comm_buzzer.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/comm/comm_pins.h"
#include "avr/common/avr_atomic.h"

/* Phase- and frequency-correct PWM counts up and down: two counts of the
 * clk/8 timer per ICR1 step. */
#define TONE_CLOCK_HZ (F_CPU / 8ul / 2ul)
#define PULSE_COUNTS 100u
/* The note clock: F_CPU / 64 / (288 + 1) = 996.5 Hz at 18.432 MHz. */
#define NOTE_TOP 288u

static volatile uint16_t note_ticks;

ISR(TIMER3_COMPA_vect)
{
    note_ticks++;
}

void comm_buzzer_init(void)
{
    COMM_BUZZER_PORT &= (uint8_t) ~(1u << COMM_BUZZER_BIT);
    COMM_BUZZER_DDR |= (uint8_t)(1u << COMM_BUZZER_BIT);
    /* Timer1: WGM 8 (TOP = ICR1), clk/8; OC1A stays off until a tone. */
    TCCR1A = 0;
    TCCR1B = (uint8_t)((1u << WGM13) | (1u << CS11));
    /* Timer3: CTC on OCR3A, clk/64. */
    TCCR3A = 0;
    OCR3A = NOTE_TOP;
    TIMSK3 = (uint8_t)(1u << OCIE3A);
    TCCR3B = (uint8_t)((1u << WGM32) | (1u << CS31) | (1u << CS30));
}

void comm_buzzer_set_tone(void *context, uint16_t hz)
{
    uint8_t state;
    (void)context;
    state = avr_atomic_begin(); /* 16-bit registers */
    if (hz == 0u || TONE_CLOCK_HZ / hz > 0xFFFFul) {
        TCCR1A = 0; /* disconnected: the pin stays low */
    } else {
        uint16_t top = (uint16_t)(TONE_CLOCK_HZ / hz);
        ICR1 = top;
        OCR1A = top > 2u * PULSE_COUNTS ? PULSE_COUNTS : (uint16_t)(top / 2u);
        TCCR1A = (uint8_t)(1u << COM1A1);
    }
    avr_atomic_end(state);
}

uint16_t comm_buzzer_take_note_ticks(void)
{
    return avr_atomic_take_count(&note_ticks);
}
