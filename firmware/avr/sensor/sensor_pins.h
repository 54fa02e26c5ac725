/*
 * The sensor unit's pin map: every signal of the 2015 board's sensor unit,
 * with the schematic's net names (docs/firmware.md shows it as a table).
 *
 *   PA0 ADC0   IR_SENSOR_1   left rear  (GP2Y0A21)
 *   PA1 ADC1   IR_SENSOR_2   left front (GP2Y0A21)
 *   PA2 ADC2   IR_SENSOR_3   right front (GP2Y0A21), see below
 *   PA3 ADC3   IR_SENSOR_4   right rear (GP2Y0A21), see below
 *   PA4 ADC4   IR_SENSOR_5   front (GP2Y0A02YK)
 *   PA5 ADC5   REFL_SENS     reflectance sensor, read to calibrate
 *   PB2 AIN0   REFL_SENS     reflectance sensor, comparator +
 *   PB3 AIN1   (R2/C2 node)  filtered reference, comparator -
 *   PB4 OC0B   (into R2)     reference PWM, Timer0 fast PWM clk/1, 78.1 kHz
 *   PD2 INT0   WHEEL_ENC_L   encoder channel A (through a NAND inverter)
 *   PB0        WHEEL_ENC_L   encoder channel B (inverted)
 *   PD3 INT1   WHEEL_ENC_R   encoder channel A (inverted)
 *   PB1        WHEEL_ENC_R   encoder channel B (inverted)
 *   PC0, PC1   SCL, SDA      I2C bus
 *   AREF       +5 V          the ADC reference (tied to VCC and AVCC)
 *
 * Right front and right rear: the 0x40 order of 2015 system section 2.2 and
 * the schematic
 * (IR_SENSOR_n on ADC n-1) put right front on ADC2; the 2015 control and PC
 * code named the third value "rear right". Nothing in 2015 settled it
 * (its regulator uses only side means). docs/bring-up.md says how to check;
 * if covering the right front sensor moves the right rear value, write the
 * calibration's right_front_on_adc3 1: the core then swaps the pair
 * (core/sensor/sensor_calibration.h). The channels below are the wiring of
 * the schematic, read in this order whatever the calibration says.
 */
#ifndef RONNY_SENSOR_PINS_H
#define RONNY_SENSOR_PINS_H

#include <avr/io.h>

/* ADC channel of each IR sensor, in 0x40 order (ronny_ir_sensor) on the
 * schematic's wiring. */
#define SENSOR_ADC_LEFT_REAR_CHANNEL 0u
#define SENSOR_ADC_LEFT_FRONT_CHANNEL 1u
#define SENSOR_ADC_RIGHT_FRONT_CHANNEL 2u
#define SENSOR_ADC_RIGHT_REAR_CHANNEL 3u
#define SENSOR_ADC_FRONT_CHANNEL 4u
#define SENSOR_ADC_REFLECTANCE_CHANNEL 5u
#define SENSOR_ADC_DIGITAL_INPUTS_OFF 0x3Fu /* DIDR0: ADC0..ADC5 analog only */

/* Encoder channel A: the external interrupts' pins. */
#define SENSOR_ENCODER_A_PINS PIND
#define SENSOR_ENCODER_A_L_BIT PD2 /* INT0 */
#define SENSOR_ENCODER_A_R_BIT PD3 /* INT1 */
/* Encoder channel B. */
#define SENSOR_ENCODER_B_PINS PINB
#define SENSOR_ENCODER_B_L_BIT PB0
#define SENSOR_ENCODER_B_R_BIT PB1

/* The tape reference PWM: OC0B. */
#define SENSOR_REFERENCE_PWM_DDR DDRB
#define SENSOR_REFERENCE_PWM_BIT PB4

#endif /* RONNY_SENSOR_PINS_H */
