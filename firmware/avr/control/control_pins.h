/*
 * Where the control unit's signals leave and enter the ATmega1284P. The
 * seed's schematic (figure 4) is a drawing not reproduced in its text; the
 * start button on PD0 (low when pressed), the auto/manual switch on PD3
 * (high = autonomous) and the two LEDs on PD1/PD2 are those of the 2015
 * code (appendix B.1); the rest is the assignment this firmware uses
 * (docs/firmware-control.md lists it for wiring).
 *
 *   PB3  OC0A   left motor PWM  (Timer0, fast PWM, 9.8 kHz)
 *   PB4  OC0B   right motor PWM
 *   PB0         left motor direction  (high = backward)
 *   PB1         right motor direction (high = backward)
 *   PD5  OC1A   claw servo pulse (Timer1, 20 ms period)
 *   PD0         start button, pull-up, low when pressed
 *   PD3         auto/manual switch, pull-up, high = autonomous
 *   PD1, PD2    green and red debug LEDs (high = lit)
 *   PC0, PC1    SCL, SDA: I2C bus (firmware/avr/common/twi.c)
 */
#ifndef RONNY_CONTROL_PINS_H
#define RONNY_CONTROL_PINS_H

#include <avr/io.h>

#define CONTROL_MOTOR_DDR DDRB
#define CONTROL_MOTOR_PORT PORTB
#define CONTROL_LEFT_PWM_BIT PB3
#define CONTROL_RIGHT_PWM_BIT PB4
#define CONTROL_LEFT_DIRECTION_BIT PB0
#define CONTROL_RIGHT_DIRECTION_BIT PB1

#define CONTROL_SERVO_DDR DDRD
#define CONTROL_SERVO_BIT PD5

#define CONTROL_INPUT_PINS PIND
#define CONTROL_INPUT_PORT PORTD
#define CONTROL_START_BUTTON_BIT PD0
#define CONTROL_MODE_SWITCH_BIT PD3

#define CONTROL_LED_DDR DDRD
#define CONTROL_LED_PORT PORTD
#define CONTROL_LED_GREEN_BIT PD1
#define CONTROL_LED_RED_BIT PD2

#endif /* RONNY_CONTROL_PINS_H */
