/*
 * The control unit's pin map: every signal of the 2015 board's control
 * unit, with the schematic's net names (docs/firmware.md shows it as a
 * table), and the levels the 2015 code drives and reads them with.
 *
 *   PB3 OC0A   MOTOR_L_PWM   left motor PWM  (Timer0 phase-correct, clk/256: 153 Hz)
 *   PB4 OC0B   MOTOR_R_PWM   right motor PWM
 *   PB0        MOTOR_L_DIR   left motor direction,  high = forward
 *   PB1        MOTOR_R_DIR   right motor direction, high = forward
 *   PD7 OC2A   SERVO_PWM     claw servo, connector P9 (Timer2 phase-correct,
 *                            clk/128: a pulse of 12.8 us per count every 3.264 ms)
 *   PD0        start button  bounce-free module, no pull-up; the 2015 code
 *                            starts on low (the calibration's
 *                            start_pressed_level, core/control/control_calibration.h)
 *   PD3        SW4           auto/manual switch to +5 V or GND, high = autonomous
 *   PD1        green LED     through 120 ohm, high = lit
 *   PD2        red LED       high = lit
 *   PC0, PC1   SCL, SDA      I2C bus (firmware/avr/common/twi.c)
 *   AREF       +5 V          (the ADC is not used)
 */
#ifndef RONNY_CONTROL_PINS_H
#define RONNY_CONTROL_PINS_H

#include <avr/io.h>

#define CONTROL_MOTOR_DDR DDRB
#define CONTROL_MOTOR_PORT PORTB
#define CONTROL_MOTOR_PINS PINB
#define CONTROL_LEFT_PWM_BIT PB3
#define CONTROL_RIGHT_PWM_BIT PB4
#define CONTROL_LEFT_DIRECTION_BIT PB0
#define CONTROL_RIGHT_DIRECTION_BIT PB1
/* The direction pin's level for forward (2015: high). */
#define CONTROL_DIRECTION_FORWARD_LEVEL 1u

#define CONTROL_SERVO_DDR DDRD
#define CONTROL_SERVO_BIT PD7

#define CONTROL_INPUT_PINS PIND
#define CONTROL_START_BUTTON_BIT PD0
#define CONTROL_MODE_SWITCH_BIT PD3

#define CONTROL_LED_DDR DDRD
#define CONTROL_LED_PORT PORTD
#define CONTROL_LED_GREEN_BIT PD1
#define CONTROL_LED_RED_BIT PD2

#endif /* RONNY_CONTROL_PINS_H */
