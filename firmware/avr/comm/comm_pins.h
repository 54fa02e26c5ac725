/*
 * The communication unit's pin map: every signal of the 2015 board's
 * communication unit, with the schematic's names (docs/firmware.md shows
 * it as a table).
 *
 *   PD0 RXD0   from the Bluetooth module (connector P12 pin 9)
 *   PD1 TXD0   to the Bluetooth module (P12 pin 7); 115200 baud 8N1
 *   PD5 OC1A   buzzer (not drawn in the schematic): Timer1 phase- and
 *              frequency-correct PWM, the tone 1.152 MHz / ICR1
 *   PB5        not connected; pull-up on, as in 2015, so it never floats
 *   PC0, PC1   SCL, SDA: I2C bus; the bus pull-ups (2 x 1 kOhm) are here
 *
 * Timers: Timer1 makes the tone, Timer3 the note clock (996.5 Hz, as in
 * 2015), Timer2 the millisecond clock (clock_timer2.c).
 */
#ifndef RONNY_COMM_PINS_H
#define RONNY_COMM_PINS_H

#include <avr/io.h>

#define COMM_BUZZER_DDR DDRD
#define COMM_BUZZER_PORT PORTD
#define COMM_BUZZER_BIT PD5

#define COMM_UNUSED_PULLUP_PORT PORTB
#define COMM_UNUSED_PULLUP_BIT PB5

#endif /* RONNY_COMM_PINS_H */
