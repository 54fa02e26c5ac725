/* The control unit's peripherals; see control_hardware.h and control_pins.h. */
#include "control_hardware.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr_atomic.h"
#include "control_claw.h"
#include "control_drive.h"
#include "control_io.h"
#include "control_pins.h"

/* Timer1 counts at F_CPU / 8 = 2.5 MHz: 5 counts per 2 microseconds. */
#define SERVO_COUNTS_PER_2_US (F_CPU / 8ul / 500000ul)
#define SERVO_TOP ((uint16_t)(CONTROL_CLAW_PERIOD_US / 2u * SERVO_COUNTS_PER_2_US - 1u))

/* Timer2: F_CPU / 256 / (155 + 1) = 500.8 Hz at 20 MHz, the closest an
 * 8-bit timer gets to 500 Hz. The core takes its time from the 1 kHz clock
 * (clock.h), so only the step rate is 0.16 % fast. */
#define TICK_PRESCALER 256ul
#define TICK_HZ 500ul
#define TICK_TOP ((uint8_t)(F_CPU / TICK_PRESCALER / TICK_HZ - 1ul))

static volatile uint8_t pending_ticks;

ISR(TIMER2_COMPA_vect)
{
    if (pending_ticks != 0xFFu) {
        ++pending_ticks;
    }
}

static void motors_init(void)
{
    CONTROL_MOTOR_DDR |= (uint8_t)((1u << CONTROL_LEFT_PWM_BIT) | (1u << CONTROL_RIGHT_PWM_BIT) |
                                   (1u << CONTROL_LEFT_DIRECTION_BIT) |
                                   (1u << CONTROL_RIGHT_DIRECTION_BIT));
    CONTROL_MOTOR_PORT &= (uint8_t) ~((1u << CONTROL_LEFT_PWM_BIT) | (1u << CONTROL_RIGHT_PWM_BIT));
    /* Fast PWM, TOP 0xFF, prescaler 8; the outputs connect when PWM > 0. */
    TCCR0A = (uint8_t)((1u << WGM01) | (1u << WGM00));
    TCCR0B = (uint8_t)(1u << CS01);
}

static void servo_init(void)
{
    CONTROL_SERVO_DDR |= (uint8_t)(1u << CONTROL_SERVO_BIT);
    /* Fast PWM with TOP in ICR1 (mode 14), non-inverting OC1A, prescaler 8. */
    ICR1 = SERVO_TOP;
    OCR1A = 0;
    TCCR1A = (uint8_t)((1u << COM1A1) | (1u << WGM11));
    TCCR1B = (uint8_t)((1u << WGM13) | (1u << WGM12) | (1u << CS11));
}

static void tick_init(void)
{
    TCCR2A = (uint8_t)(1u << WGM21); /* CTC */
    OCR2A = TICK_TOP;
    TIMSK2 = (uint8_t)(1u << OCIE2A);
    TCCR2B = (uint8_t)((1u << CS22) | (1u << CS21)); /* prescaler 256 */
}

static void pins_init(void)
{
    CONTROL_LED_DDR |= (uint8_t)((1u << CONTROL_LED_GREEN_BIT) | (1u << CONTROL_LED_RED_BIT));
    CONTROL_LED_PORT &= (uint8_t) ~((1u << CONTROL_LED_GREEN_BIT) | (1u << CONTROL_LED_RED_BIT));
    /* Inputs with pull-ups. */
    CONTROL_INPUT_PORT |= (uint8_t)((1u << CONTROL_START_BUTTON_BIT) |
                                    (1u << CONTROL_MODE_SWITCH_BIT));
}

void control_hardware_init(void)
{
    pins_init();
    motors_init();
    servo_init();
    tick_init();
}

uint8_t control_hardware_take_ticks(void)
{
    uint8_t state = avr_atomic_begin();
    uint8_t ticks = pending_ticks;
    pending_ticks = 0;
    avr_atomic_end(state);
    return ticks;
}

static void set_direction(uint8_t bit, uint8_t direction)
{
    if (direction == CONTROL_MOTOR_BACKWARD) {
        CONTROL_MOTOR_PORT |= (uint8_t)(1u << bit);
    } else {
        CONTROL_MOTOR_PORT &= (uint8_t) ~(1u << bit);
    }
}

void control_hardware_set_motors(void *context, uint8_t left_pwm, uint8_t left_direction,
                                 uint8_t right_pwm, uint8_t right_direction)
{
    (void)context;
    set_direction(CONTROL_LEFT_DIRECTION_BIT, left_direction);
    set_direction(CONTROL_RIGHT_DIRECTION_BIT, right_direction);
    OCR0A = left_pwm;
    OCR0B = right_pwm;
    /* Fast PWM at OCR 0 still gives a spike per period: disconnect instead. */
    uint8_t outputs = TCCR0A & (uint8_t) ~((1u << COM0A1) | (1u << COM0B1));
    if (left_pwm != 0u) {
        outputs |= (uint8_t)(1u << COM0A1);
    }
    if (right_pwm != 0u) {
        outputs |= (uint8_t)(1u << COM0B1);
    }
    TCCR0A = outputs;
}

void control_hardware_set_claw(void *context, uint16_t pulse_us)
{
    (void)context;
    uint16_t counts = (uint16_t)((uint32_t)pulse_us / 2u * SERVO_COUNTS_PER_2_US);
    uint8_t state = avr_atomic_begin(); /* 16-bit register write */
    OCR1A = counts;
    avr_atomic_end(state);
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

uint8_t control_hardware_start_pressed(void)
{
    return (CONTROL_INPUT_PINS & (1u << CONTROL_START_BUTTON_BIT)) == 0u;
}

uint8_t control_hardware_switch_autonomous(void)
{
    return (CONTROL_INPUT_PINS & (1u << CONTROL_MODE_SWITCH_BIT)) != 0u;
}
