/*
 * What the control core drives: the output interface a hardware layer (the
 * ATmega1284P main, the simulator, a test) hands to control_init. Every
 * function gets the context pointer given to control_init.
 */
#ifndef CONTROL_IO_H
#define CONTROL_IO_H

#include <stdint.h>

#include "core/bus/bus_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_LED_GREEN 0x01u
#define CONTROL_LED_RED 0x02u

typedef struct {
    /* One whole protocol frame to a 7-bit bus address (bus_address.h). */
    bus_send_fn bus_send;
    /* PWM 0..255 and direction (control_motor_direction) of each motor. */
    void (*set_motors)(void *context, uint8_t left_pwm, uint8_t left_direction,
                       uint8_t right_pwm, uint8_t right_direction);
    /* Claw servo pulse width in microseconds (control_claw.h). */
    void (*set_claw)(void *context, uint16_t pulse_us);
    /* CONTROL_LED_* bits that are lit. */
    void (*set_leds)(void *context, uint8_t leds);
} control_io;

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_IO_H */
