/* The control unit's peripherals; see control_hardware.h and control_pins.h. */
#include "avr/control/control_hardware.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"
#include "avr/control/control_pins.h"
#include "avr/control/motor_outputs.h"
#include "core/control/control_io.h"

/* Timer1 (CTC, clk/64) interrupts at exactly 500 Hz: F_CPU / 64 / 625.
 * (2015 used OCR1A 625, one count long: 499.2 Hz.) */
#define TICK_PRESCALER 64ul
#define TICK_HZ 500ul
#define TICK_TOP ((uint16_t)(F_CPU / TICK_PRESCALER / TICK_HZ - 1ul))

/* Timer2 phase-correct PWM at clk/128 counts up and down: a pulse of
 * 2 * 128 / F_CPU = 12.8 us per count of OCR2A (at 20 MHz). */
#define SERVO_PRESCALER 128ul
#define SERVO_NS_PER_COUNT (2ul * SERVO_PRESCALER * (1000000000ul / F_CPU))

static volatile uint16_t pending_ticks;

ISR(TIMER1_COMPA_vect)
{
    ++pending_ticks;
}

static void servo_init(void)
{
    CONTROL_SERVO_DDR |= (uint8_t)(1u << CONTROL_SERVO_BIT);
    OCR2A = 0; /* no pulse until the claw is commanded */
    /* Phase-correct PWM, TOP 0xFF, non-inverting on OC2A, clk/128. */
    TCCR2A = (uint8_t)((1u << COM2A1) | (1u << WGM20));
    TCCR2B = (uint8_t)((1u << CS22) | (1u << CS20));
}

static void tick_init(void)
{
    TCCR1A = 0;
    OCR1A = TICK_TOP;
    TIMSK1 = (uint8_t)(1u << OCIE1A);
    TCCR1B = (uint8_t)((1u << WGM12) | (1u << CS11) | (1u << CS10)); /* CTC, clk/64 */
}

static void pins_init(void)
{
    CONTROL_LED_DDR |= (uint8_t)((1u << CONTROL_LED_GREEN_BIT) | (1u << CONTROL_LED_RED_BIT));
    CONTROL_LED_PORT &= (uint8_t) ~((1u << CONTROL_LED_GREEN_BIT) | (1u << CONTROL_LED_RED_BIT));
    /* PD0 and PD3 are plain inputs: the button module and SW4 drive them
     * both ways, so no pull-ups (the reset state). */
}

void control_hardware_init(void)
{
    pins_init();
    motor_outputs_init();
    servo_init();
    tick_init();
}

uint16_t control_hardware_take_ticks(void)
{
    return avr_atomic_take_count(&pending_ticks);
}

void control_hardware_set_motors(void *context, uint8_t left_pwm, uint8_t left_direction,
                                 uint8_t right_pwm, uint8_t right_direction)
{
    (void)context;
    motor_outputs_set(left_pwm, left_direction, right_pwm, right_direction);
}

void control_hardware_set_claw(void *context, uint16_t pulse_us)
{
    (void)context;
    uint32_t counts = ((uint32_t)pulse_us * 1000ul + SERVO_NS_PER_COUNT / 2u) / SERVO_NS_PER_COUNT;
    OCR2A = (uint8_t)(counts > 255u ? 255u : counts);
}

void control_hardware_set_leds(void *context, uint8_t leds)
{
    (void)context;
    uint8_t port = CONTROL_LED_PORT &
                   (uint8_t) ~((1u << CONTROL_LED_GREEN_BIT) | (1u << CONTROL_LED_RED_BIT));
    if (leds & CONTROL_LED_GREEN) {
        port |= (uint8_t)(1u << CONTROL_LED_GREEN_BIT);
    }
    if (leds & CONTROL_LED_RED) {
        port |= (uint8_t)(1u << CONTROL_LED_RED_BIT);
    }
    CONTROL_LED_PORT = port;
}

uint8_t control_hardware_start_level(void)
{
    return (CONTROL_INPUT_PINS & (1u << CONTROL_START_BUTTON_BIT)) ? 1u : 0u;
}

uint8_t control_hardware_switch_autonomous(void)
{
    return (CONTROL_INPUT_PINS & (1u << CONTROL_MODE_SWITCH_BIT)) != 0u;
}
