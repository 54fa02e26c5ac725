/*
 * The seed's fitted polynomials from ADC value to millimetres (equations 7
 * and 8). Host only: the table generator evaluates them in double precision
 * to build the lookup tables, and the tests compare the tables against them.
 * The chip never evaluates a polynomial.
 */
#ifndef RONNY_IR_POLYNOMIAL_H
#define RONNY_IR_POLYNOMIAL_H

#include "ir_distance.h"

#ifdef __cplusplus
extern "C" {
#endif

/* y(x) of a model's polynomial, x the ADC value. */
double ir_polynomial_mm(ir_model model, double adc);

/* Measuring range of a model in mm: IR_*_MIN_MM / IR_*_MAX_MM. */
unsigned ir_model_min_mm(ir_model model);
unsigned ir_model_max_mm(ir_model model);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_IR_POLYNOMIAL_H */
