/*
 * IR sensor reading (10-bit ADC value) to distance in millimetres.
 *
 * The conversion is a table lookup over each model's valid span of ADC
 * values. The tables are generated at build time by ir_table_generator from
 * the two fitted polynomials (ir_polynomial.c, the only place the
 * coefficients are written) and live in flash on the chip (ronny_flash.h).
 */
#ifndef RONNY_IR_DISTANCE_H
#define RONNY_IR_DISTANCE_H

#include <stdint.h>

#include "protocol/ronny_flash.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Highest value of the 10-bit ADC. */
#define IR_ADC_MAX 1023u

/* The two sensor models: GP2Y0A21 for sensors 1-4 (the four side sensors),
 * GP2Y0A02YK for sensor 5 (front). */
typedef enum {
    IR_MODEL_SHORT = 0, /* 71..304 mm */
    IR_MODEL_LONG = 1,  /* 148..891 mm */
    IR_MODEL_COUNT = 2
} ir_model;

/*
 * The valid span of each model, cut by ADC value as the 2015 tables were:
 * a smaller ADC value is a longer distance. Below the span the sensor sees
 * nothing within its range (RONNY_IR_ABOVE_RANGE); above it the object is
 * closer than the range (RONNY_IR_BELOW_RANGE). Equation (7) has its
 * minimum at ADC 651 and rises again beyond, which is why the span is cut
 * by ADC and not by comparing millimetres with 71..304.
 */
#define IR_SHORT_FIRST_ADC 190u /* 304 mm */
#define IR_SHORT_LAST_ADC 650u  /* 71 mm */
#define IR_LONG_FIRST_ADC 140u  /* 891 mm */
#define IR_LONG_LAST_ADC 550u   /* 148 mm */
#define IR_SHORT_TABLE_LENGTH (IR_SHORT_LAST_ADC - IR_SHORT_FIRST_ADC + 1u) /* 461 */
#define IR_LONG_TABLE_LENGTH (IR_LONG_LAST_ADC - IR_LONG_FIRST_ADC + 1u)    /* 411 */

/* ir_table_short[x - IR_SHORT_FIRST_ADC] is the distance for ADC value x of
 * the span: round half up of 10 times the polynomial (centimetres). The
 * tables are non-increasing. Generated into ir_tables.c. */
extern const uint16_t ir_table_short[IR_SHORT_TABLE_LENGTH] RONNY_FLASH_STORAGE;
extern const uint16_t ir_table_long[IR_LONG_TABLE_LENGTH] RONNY_FLASH_STORAGE;

/* The model of a sensor position in 0x40 order (ronny_ir_sensor): the front
 * sensor is sensor 5, the four side sensors are sensors 1-4. */
ir_model ir_model_of_sensor(ronny_ir_sensor sensor);

/* First and last ADC value of a model's span. */
static inline uint16_t ir_first_adc(ir_model model)
{
    return model == IR_MODEL_LONG ? IR_LONG_FIRST_ADC : IR_SHORT_FIRST_ADC;
}

static inline uint16_t ir_last_adc(ir_model model)
{
    return model == IR_MODEL_LONG ? IR_LONG_LAST_ADC : IR_SHORT_LAST_ADC;
}

/* Distance in mm for an ADC reading: the table entry inside the span,
 * RONNY_IR_ABOVE_RANGE below it, RONNY_IR_BELOW_RANGE above it. */
uint16_t ir_distance_mm(ir_model model, uint16_t adc);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_IR_DISTANCE_H */
