/* Motor PWM and direction without a backward pulse; see motor_outputs.h. */
#include "avr/control/motor_outputs.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"
#include "avr/control/control_pins.h"
#include "core/control/control_drive.h"

/* One motor: its pins, its compare channel, and a direction waiting for
 * the moment it may change. */
typedef struct {
    uint8_t pwm_bit;       /* OC0x on PORTB */
    uint8_t direction_bit; /* on PORTB */
    uint8_t compare_interrupt; /* OCIE0A or OCIE0B */
    volatile uint8_t direction;  /* on the pin now */
    volatile uint8_t pending;    /* 1: `wanted` waits for a safe moment */
    volatile uint8_t wanted;
} motor_output;

static motor_output left_motor = {CONTROL_LEFT_PWM_BIT, CONTROL_LEFT_DIRECTION_BIT, OCIE0A,
                                  CONTROL_MOTOR_FORWARD, 0, CONTROL_MOTOR_FORWARD};
static motor_output right_motor = {CONTROL_RIGHT_PWM_BIT, CONTROL_RIGHT_DIRECTION_BIT, OCIE0B,
                                   CONTROL_MOTOR_FORWARD, 0, CONTROL_MOTOR_FORWARD};

static void drive_direction_pin(motor_output *motor, uint8_t direction)
{
    uint8_t high = (direction == CONTROL_MOTOR_FORWARD) == (CONTROL_DIRECTION_FORWARD_LEVEL != 0u);
    if (high) {
        CONTROL_MOTOR_PORT |= (uint8_t)(1u << motor->direction_bit);
    } else {
        CONTROL_MOTOR_PORT &= (uint8_t) ~(1u << motor->direction_bit);
    }
    motor->direction = direction;
}

static uint8_t output_high(const motor_output *motor)
{
    return (CONTROL_MOTOR_PINS & (1u << motor->pwm_bit)) ? 1u : 0u;
}

/* 1 while Timer0 counts up. It steps once per 256 CPU cycles (clk/256):
 * wait for one step (at most 13 us at 20 MHz; interrupts are off). At TOP
 * it goes 255 -> 254, at BOTTOM 0 -> 1. */
static uint8_t counting_up(void)
{
    uint8_t first = TCNT0;
    uint8_t next;
    do {
        next = TCNT0;
    } while (next == first);
    return next > first ? 1u : 0u;
}

static void finish_change(motor_output *motor)
{
    drive_direction_pin(motor, motor->wanted);
    motor->pending = 0;
    TIMSK0 &= (uint8_t) ~(1u << motor->compare_interrupt);
    if (!left_motor.pending && !right_motor.pending) {
        TIMSK0 &= (uint8_t) ~(1u << TOIE0);
    }
}

/* Called with interrupts off. */
static void want_direction(motor_output *motor, uint8_t direction)
{
    if (direction == motor->direction) {
        /* Unchanged, or a change taken back before it was due. */
        if (motor->pending) {
            motor->wanted = direction;
            finish_change(motor);
        }
        return;
    }
    motor->wanted = direction;
    if (motor->pending) {
        return;
    }
    motor->pending = 1;
    if (!output_high(motor) && counting_up()) {
        finish_change(motor);
        return;
    }
    TIFR0 = (uint8_t)((1u << motor->compare_interrupt) | (1u << TOV0)); /* OCF0x, TOV0: the same bits */
    TIMSK0 |= (uint8_t)((1u << motor->compare_interrupt) | (1u << TOIE0));
}

/* A pulse's end (output low) is the moment; its start is not. */
static void at_compare(motor_output *motor)
{
    if (motor->pending && !output_high(motor)) {
        finish_change(motor);
    }
}

ISR(TIMER0_COMPA_vect)
{
    at_compare(&left_motor);
}

ISR(TIMER0_COMPB_vect)
{
    at_compare(&right_motor);
}

/* BOTTOM with the output low: a duty of 0 until TOP, where the new one
 * takes over. */
ISR(TIMER0_OVF_vect)
{
    at_compare(&left_motor);
    at_compare(&right_motor);
}

void motor_outputs_init(void)
{
    CONTROL_MOTOR_DDR |= (uint8_t)((1u << CONTROL_LEFT_PWM_BIT) | (1u << CONTROL_RIGHT_PWM_BIT) |
                                   (1u << CONTROL_LEFT_DIRECTION_BIT) |
                                   (1u << CONTROL_RIGHT_DIRECTION_BIT));
    drive_direction_pin(&left_motor, CONTROL_MOTOR_FORWARD);
    drive_direction_pin(&right_motor, CONTROL_MOTOR_FORWARD);
    OCR0A = 0;
    OCR0B = 0;
    /* Phase-correct PWM, TOP 0xFF, non-inverting on OC0A and OC0B, clk/256:
     * 153 Hz, the 2015 setting; at OCR 0 the output stays low. */
    TCCR0A = (uint8_t)((1u << COM0A1) | (1u << COM0B1) | (1u << WGM00));
    TCCR0B = (uint8_t)(1u << CS02);
}

void motor_outputs_set(uint8_t left_pwm, uint8_t left_direction, uint8_t right_pwm,
                       uint8_t right_direction)
{
    uint8_t state = avr_atomic_begin();
    OCR0A = left_pwm;
    OCR0B = right_pwm;
    want_direction(&left_motor, left_direction);
    want_direction(&right_motor, right_direction);
    avr_atomic_end(state);
}
