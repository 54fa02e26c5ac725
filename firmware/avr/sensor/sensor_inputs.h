/*
 * The sensor unit's edge inputs: the two encoders' channel A interrupts
 * (INT0, INT1, rising edges: one tick per tooth, 150 per wheel turn) and
 * the analog comparator (tape). The interrupts only record what happened;
 * the main loop hands it to the core, so the core never runs inside an
 * interrupt.
 */
#ifndef RONNY_SENSOR_INPUTS_H
#define RONNY_SENSOR_INPUTS_H

#include <stdint.h>

#include "core/sensor/quadrature.h"

/* One encoder edge as recorded by its interrupt. */
typedef struct {
    sensor_encoder encoder; /* the connector whose channel A rose */
    uint8_t a_level;
    uint8_t b_level;
} sensor_encoder_event;

void sensor_inputs_init(void);

/* Takes the oldest recorded encoder edge. Returns 0 when none. */
int sensor_inputs_next_encoder_edge(sensor_encoder_event *event);

/* Encoder edges lost because the main loop fell behind. */
uint16_t sensor_inputs_encoder_overflows(void);

/* 1 once after the comparator went above the reference (however briefly). */
int sensor_inputs_take_comparator_rise(void);

/* The comparator now: 1 = tape sensor above the reference. */
uint8_t sensor_inputs_comparator_level(void);

/* Sets the reference PWM duty (Timer0 fast PWM on OC0B, 78 kHz). */
void sensor_inputs_set_reference(uint8_t duty);

#endif /* RONNY_SENSOR_INPUTS_H */
