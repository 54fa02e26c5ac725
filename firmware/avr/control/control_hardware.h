/*
 * The control unit's peripherals on the ATmega1284P, as the 2015 board
 * uses them: motor PWM and direction pins (Timer0), the 500 Hz control
 * tick (Timer1), the claw servo (Timer2), the LEDs, the start button and
 * the mode switch (control_pins.h). Timer3 is the millisecond clock.
 *
 * The tick interrupt only counts: the core (mission, flood fills, the
 * regulator) runs in the main loop, one step per counted tick, so a flood
 * fill never runs inside an interrupt and every core call comes from one
 * context. The 2015 code ramped the motors inside the interrupt; here the
 * same ramp runs in control_tick, 500 times a second.
 */
#ifndef RONNY_CONTROL_HARDWARE_H
#define RONNY_CONTROL_HARDWARE_H

#include <stdint.h>

/* All pins and timers; the tick interrupt starts counting at sei(). */
void control_hardware_init(void);

/* Ticks counted since the last call. */
uint16_t control_hardware_take_ticks(void);

/* The output interface of the core (control_io.h); context is unused. */
void control_hardware_set_motors(void *context, uint8_t left_pwm, uint8_t left_direction,
                                 uint8_t right_pwm, uint8_t right_direction);
void control_hardware_set_claw(void *context, uint16_t pulse_us);
void control_hardware_set_leds(void *context, uint8_t leds);

/* Raw input levels (debounced by core/control/control_debounce.h). */
/* PD0, the start button: its level (which level is a press is the
 * calibration's start_pressed_level). */
uint8_t control_hardware_start_level(void);
uint8_t control_hardware_switch_autonomous(void);

#endif /* RONNY_CONTROL_HARDWARE_H */
