/*
 * The communication unit's buzzer on PD5 / OC1A, as the 2015 board drives
 * it: Timer1 in phase- and frequency-correct PWM with TOP in ICR1 at clk/8,
 * so the tone is F_CPU / 16 / ICR1 (1.152 MHz / ICR1) and each pulse is
 * OCR1A = 100 counts (86.8 us) long. The note clock is Timer3 in CTC at
 * clk/64 with OCR3A 288: 996.5 Hz, the 2015 setting; its interrupt only
 * counts, and the main loop hands the counted ticks to the core's player.
 */
#ifndef RONNY_COMM_BUZZER_H
#define RONNY_COMM_BUZZER_H

#include <stdint.h>

void comm_buzzer_init(void);

/* A tone in Hz, 0 for silence. Matches comm_unit_outputs.set_tone. */
void comm_buzzer_set_tone(void *context, uint16_t hz);

/* Note ticks counted since the last call. */
uint16_t comm_buzzer_take_note_ticks(void);

#endif /* RONNY_COMM_BUZZER_H */
