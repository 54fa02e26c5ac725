#include "avr/sensor/sensor_adc.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"
#include "avr/sensor/sensor_pins.h"

#define ROUND_CHANNELS (RONNY_IR_COUNT + 1u) /* five IR, then reflectance */

static volatile uint16_t results[ROUND_CHANNELS];
static volatile uint8_t next_channel; /* index in the round being converted */
static volatile uint8_t running;
static volatile uint8_t finished;

/* Channel of each index of a round: the IR sensors in 0x40 order, then the
 * reflectance sensor. */
static const uint8_t round_channels[ROUND_CHANNELS] = {
    SENSOR_ADC_LEFT_REAR_CHANNEL,  SENSOR_ADC_LEFT_FRONT_CHANNEL, SENSOR_ADC_RIGHT_FRONT_CHANNEL,
    SENSOR_ADC_RIGHT_REAR_CHANNEL, SENSOR_ADC_FRONT_CHANNEL,      SENSOR_ADC_REFLECTANCE_CHANNEL};

static void start_conversion(uint8_t index)
{
    /* REFS = 00: the AREF pin, which the board ties to +5 V. Selecting AVCC
     * or the internal reference would short them against that supply. */
    ADMUX = round_channels[index];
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

void sensor_adc_start_round(void *context)
{
    (void)context;
    if (running) {
        return;
    }
    running = 1;
    finished = 0;
    next_channel = 0;
    start_conversion(0);
}

int sensor_adc_take_round(void *context, sensor_samples *samples)
{
    uint8_t i;
    (void)context;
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
