#include "avr/sensor/sensor_inputs.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/sensor/sensor_pins.h"
#include "core/bus/byte_ring.h"

/* Encoder edges packed in a byte: bit 0 connector, bit 1 A, bit 2 B. Both
 * interrupts produce (they never nest), the main loop consumes. 64 slots
 * hold 20 ms of edges at top speed. */
#define EVENT_CONNECTOR_R 0x01u
#define EVENT_A_HIGH 0x02u
#define EVENT_B_HIGH 0x04u
#define ENCODER_RING_SIZE 64u

static volatile uint8_t encoder_storage[ENCODER_RING_SIZE];
static byte_ring encoder_ring;
static volatile uint8_t comparator_rose;

static void record_edge(uint8_t connector_bit, uint8_t a_bit, uint8_t b_bit)
{
    uint8_t event = connector_bit;
    if (SENSOR_ENCODER_A_PINS & (1u << a_bit)) {
        event |= EVENT_A_HIGH;
    }
    if (SENSOR_ENCODER_B_PINS & (1u << b_bit)) {
        event |= EVENT_B_HIGH;
    }
    byte_ring_put(&encoder_ring, event);
}

ISR(INT0_vect)
{
    record_edge(0, SENSOR_ENCODER_A_L_BIT, SENSOR_ENCODER_B_L_BIT);
}

ISR(INT1_vect)
{
    record_edge(EVENT_CONNECTOR_R, SENSOR_ENCODER_A_R_BIT, SENSOR_ENCODER_B_R_BIT);
}

ISR(ANALOG_COMP_vect)
{
    comparator_rose = 1;
}

void sensor_inputs_init(void)
{
    byte_ring_init(&encoder_ring, encoder_storage, ENCODER_RING_SIZE);
    /* Encoders: inputs (the default), INT0/INT1 on rising edges. */
    EICRA = (uint8_t)((1u << ISC01) | (1u << ISC00) | (1u << ISC11) | (1u << ISC10));
    EIFR = (uint8_t)((1u << INTF0) | (1u << INTF1));
    EIMSK = (uint8_t)((1u << INT0) | (1u << INT1));
    /* Comparator: AIN0 (sensor) against AIN1 (reference), interrupt on the
     * rising output edge; digital input buffers off on both pins. */
    DIDR1 = (uint8_t)((1u << AIN0D) | (1u << AIN1D));
    ACSR = (uint8_t)((1u << ACI) | (1u << ACIE) | (1u << ACIS1) | (1u << ACIS0));
    /* Reference PWM: Timer0 fast PWM, non-inverting on OC0B, clk/1 (78.1
     * kHz; duty (OCR0B + 1) / 256). OC0A stays off: its pin is AIN1. */
    SENSOR_REFERENCE_PWM_DDR |= (uint8_t)(1u << SENSOR_REFERENCE_PWM_BIT);
    TCCR0A = (uint8_t)((1u << COM0B1) | (1u << WGM01) | (1u << WGM00));
    TCCR0B = (uint8_t)(1u << CS00);
}

int sensor_inputs_next_encoder_edge(sensor_encoder_event *event)
{
    uint8_t packed;
    if (!byte_ring_get(&encoder_ring, &packed)) {
        return 0;
    }
    event->encoder = (packed & EVENT_CONNECTOR_R) ? SENSOR_ENCODER_R : SENSOR_ENCODER_L;
    event->a_level = (packed & EVENT_A_HIGH) ? 1u : 0u;
    event->b_level = (packed & EVENT_B_HIGH) ? 1u : 0u;
    return 1;
}

uint16_t sensor_inputs_encoder_overflows(void)
{
    return encoder_ring.overflows;
}

int sensor_inputs_take_comparator_rise(void)
{
    if (!comparator_rose) {
        return 0;
    }
    comparator_rose = 0;
    return 1;
}

uint8_t sensor_inputs_comparator_level(void)
{
    return (ACSR & (1u << ACO)) ? 1u : 0u;
}

void sensor_inputs_set_reference(uint8_t duty)
{
    OCR0B = duty;
}
