/*
 * When the sensor unit's main loop starts an ADC round (the five IR
 * channels and the reflectance channel, converted one after the other) and
 * when it hands a finished round to the core: the same rule for the chip,
 * the simulator and the tests.
 *
 * Each main-loop pass first takes the round in flight if it is complete,
 * then starts a new one if samples are due and none is in flight. A round
 * in flight is never restarted, so a round cannot be thrown away by the
 * next "samples due" (the core clears that only when it gets the samples),
 * and the order of the two checks does not matter.
 *
 * The port is the ADC: start begins a round, take reports whether the round
 * started last is complete and copies it out.
 */
#ifndef RONNY_ADC_ROUNDS_H
#define RONNY_ADC_ROUNDS_H

#include <stdint.h>

#include "core/sensor/sensor_unit.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    void *context;
    void (*start)(void *context);
    int (*take)(void *context, sensor_samples *samples);
} adc_round_port;

typedef struct {
    adc_round_port port;
    uint8_t in_flight; /* a round was started and not yet taken */
    uint32_t started;
    uint32_t taken;
} adc_rounds;

/* port is copied. */
void adc_rounds_init(adc_rounds *rounds, const adc_round_port *port);

/* One main-loop pass at now_ms. Returns 1 when it handed a round to the
 * unit (sensor_unit_samples, which sends 0x40). */
int adc_rounds_pass(adc_rounds *rounds, sensor_unit *unit, uint32_t now_ms);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_ADC_ROUNDS_H */
