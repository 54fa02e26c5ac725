/*
 * Where the sensor unit's signals enter the ATmega1284P. The seed's
 * schematic (figure 8) is a drawing not reproduced in its text, so this is
 * the assignment the firmware uses; docs/firmware.md lists it for wiring.
 *
 *   PA0..PA4  ADC0..ADC4  IR sensors in 0x40 order: left rear, left front,
 *                         right front, right rear (sensors 1-4, GP2Y0A21)
 *                         and front (sensor 5, GP2Y0A02YK)
 *   PA5       ADC5        reflectance sensor voltage (read for calibration)
 *   PB2       AIN0        reflectance sensor voltage (comparator +)
 *   PB3       AIN1        filtered reference PWM (comparator -)
 *   PD7       OC2A        reference PWM out (4.7 kOhm / 100 uF low pass)
 *   PD2       INT0        left encoder channel A
 *   PD4                   left encoder channel B
 *   PD3       INT1        right encoder channel A
 *   PD5                   right encoder channel B
 *   PC0, PC1  SCL, SDA    I2C bus
 */
#ifndef RONNY_SENSOR_PINS_H
#define RONNY_SENSOR_PINS_H

#include <avr/io.h>

#define SENSOR_ADC_IR_FIRST_CHANNEL 0u /* ADC0..ADC4 in ronny_ir_sensor order */
#define SENSOR_ADC_REFLECTANCE_CHANNEL 5u
#define SENSOR_ADC_DIGITAL_INPUTS_OFF 0x3Fu /* DIDR0: ADC0..ADC5 analog only */

#define SENSOR_ENCODER_B_PINS PIND
#define SENSOR_ENCODER_A_LEFT_BIT PD2
#define SENSOR_ENCODER_A_RIGHT_BIT PD3
#define SENSOR_ENCODER_B_LEFT_BIT PD4
#define SENSOR_ENCODER_B_RIGHT_BIT PD5

#define SENSOR_REFERENCE_PWM_DDR DDRD
#define SENSOR_REFERENCE_PWM_BIT PD7

#endif /* RONNY_SENSOR_PINS_H */
