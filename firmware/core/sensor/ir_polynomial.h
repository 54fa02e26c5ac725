/*
 * The fitted polynomials from ADC value to distance of the two IR sensor
 * models (equations 7 and 8 of 2015 system section 7.1, with their leading
 * coefficients corrected: printed ten times too large). x is the raw
 * 10-bit ADC value, the result is in centimetres.
 *
 * Host only: the table generator evaluates them to build the lookup tables,
 * the tests compare the tables against them, and the simulator's IR model
 * inverts them to make ADC values. The chip never evaluates a polynomial.
 */
#ifndef RONNY_IR_POLYNOMIAL_H
#define RONNY_IR_POLYNOMIAL_H

#include "core/sensor/ir_distance.h"

#ifdef __cplusplus
extern "C" {
#endif

/* P(x) of a model's polynomial in centimetres, x the ADC value. */
double ir_polynomial_cm(ir_model model, double adc);

/* The table's millimetres for an ADC value: round half up of 10 P(x). */
unsigned ir_polynomial_table_mm(ir_model model, unsigned adc);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_IR_POLYNOMIAL_H */
