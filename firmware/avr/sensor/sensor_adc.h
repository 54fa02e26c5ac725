/*
 * One sampling round of the sensor unit: the five IR channels and the
 * reflectance channel converted one after the other by the ADC interrupt
 * (about 0.6 ms in all), so the main loop never waits for a conversion.
 */
#ifndef RONNY_SENSOR_ADC_H
#define RONNY_SENSOR_ADC_H

#include <stdint.h>

#include "core/sensor/sensor_unit.h"

/* AREF reference (the board ties AREF to +5 V), ADC clock F_CPU/128
 * (156 kHz at 20 MHz). */
void sensor_adc_init(void);

/* Starts a round (does nothing while one is running). The two calls are
 * the port of adc_rounds.h, which decides when (context unused). */
void sensor_adc_start_round(void *context);

/* 1 once, when a round has finished; fills *samples. */
int sensor_adc_take_round(void *context, sensor_samples *samples);

#endif /* RONNY_SENSOR_ADC_H */
