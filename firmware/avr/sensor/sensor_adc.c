#include "sensor_adc.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr_atomic.h"
#include "sensor_pins.h"

#define ROUND_CHANNELS (RONNY_IR_COUNT + 1u) /* five IR, then reflectance */

static volatile uint16_t results[ROUND_CHANNELS];
static volatile uint8_t next_channel; /* index in the round being converted */
static volatile uint8_t running;
static volatile uint8_t finished;

static uint8_t adc_channel_of(uint8_t index)
{
    return index < RONNY_IR_COUNT ? (uint8_t)(SENSOR_ADC_IR_FIRST_CHANNEL + index)
                                  : (uint8_t)SENSOR_ADC_REFLECTANCE_CHANNEL;
}

static void start_conversion(uint8_t index)
{
    ADMUX = (uint8_t)((1u << REFS0) | adc_channel_of(index)); /* AVCC reference */
    ADCSRA |= (uint8_t)(1u << ADSC);
}

ISR(ADC_vect)
{
    results[next_channel] = ADC;
    next_channel++;
    if (next_channel < ROUND_CHANNELS) {
        start_conversion(next_channel);
    } else {
        running = 0;
        finished = 1;
    }
}

void sensor_adc_init(void)
{
    DIDR0 = SENSOR_ADC_DIGITAL_INPUTS_OFF;
    ADCSRA = (uint8_t)((1u << ADEN) | (1u << ADIE) | (1u << ADPS2) | (1u << ADPS1) |
                       (1u << ADPS0)); /* enabled, interrupt, clk/128 */
}

int sensor_adc_start_round(void)
{
    if (running) {
        return 0;
    }
    running = 1;
    finished = 0;
    next_channel = 0;
    start_conversion(0);
    return 1;
}

int sensor_adc_take_round(sensor_samples *samples)
{
    uint8_t i;
    if (!finished) {
        return 0;
    }
    /* The round is complete and no conversion runs: no interrupt writes
     * results[] until the next start. */
    for (i = 0; i < RONNY_IR_COUNT; i++) {
        samples->ir_adc[i] = results[i];
    }
    samples->reflectance_adc = results[RONNY_IR_COUNT];
    finished = 0;
    return 1;
}
