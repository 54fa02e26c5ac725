/*
 * The sensor unit on the ATmega1284P (20 MHz): wires the portable core
 * (firmware/core/sensor) to the chip. Interrupts record inputs; this loop
 * hands them to the core with the time.
 */
#include <avr/interrupt.h>

#include "avr/common/avr_eeprom.h"
#include "avr/common/clock.h"
#include "avr/common/twi.h"
#include "avr/sensor/sensor_adc.h"
#include "avr/sensor/sensor_inputs.h"
#include "core/bus/bus_address.h"
#include "core/sensor/adc_rounds.h"
#include "core/sensor/sensor_unit.h"

static sensor_unit unit;
static adc_rounds rounds;

static void set_reference_pwm(void *context, uint8_t duty)
{
    (void)context;
    sensor_inputs_set_reference(duty);
}

static void hand_over_encoder_edges(uint32_t now_ms)
{
    sensor_encoder_event event;
    while (sensor_inputs_next_encoder_edge(&event)) {
        sensor_unit_encoder_edge(&unit, event.encoder, event.a_level, event.b_level, now_ms);
    }
}

static void hand_over_comparator(uint32_t now_ms)
{
    /* A rise the loop did not see as a level still counts as an edge. */
    if (sensor_inputs_take_comparator_rise()) {
        sensor_unit_comparator(&unit, 1, now_ms);
    }
    sensor_unit_comparator(&unit, sensor_inputs_comparator_level(), now_ms);
}

static void hand_over_bus_frames(uint32_t now_ms)
{
    bus_frame frame;
    while (twi_receive(&frame)) {
        sensor_unit_bus_frame(&unit, frame.data, frame.length, now_ms);
    }
}

int main(void)
{
    static const adc_round_port adc = {0, sensor_adc_start_round, sensor_adc_take_round};
    sensor_unit_outputs outputs;
    outputs.context = 0;
    outputs.bus_send = twi_send;
    outputs.set_reference_pwm = set_reference_pwm;

    clock_init(F_CPU);
    twi_init(BUS_ADDRESS_SENSOR, F_CPU, TWI_SCL_HZ);
    sensor_adc_init();
    sensor_inputs_init();
    sensor_unit_init(&unit, &outputs, clock_now_ms());
    sensor_unit_attach_eeprom(&unit, &avr_eeprom);
    adc_rounds_init(&rounds, &adc);
    sei();

    for (;;) {
        uint32_t now_ms = clock_now_ms();
        hand_over_encoder_edges(now_ms);
        hand_over_comparator(now_ms);
        adc_rounds_pass(&rounds, &unit, now_ms);
        hand_over_bus_frames(now_ms);
    }
}
