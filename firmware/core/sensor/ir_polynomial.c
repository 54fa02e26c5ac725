#include "core/sensor/ir_polynomial.h"

#include <math.h>

/*
 * Equations (7) and (8) (2015 system section 7.1): the only place these
 * coefficients are written. Lowest power first, result in centimetres. The
 * leading coefficients a4 and b5 are printed ten times too large in the
 * 2015 documentation
 * (1.3804522e-8, -3.87658e-10); with the corrected values below the
 * polynomials reproduce all 872 entries of the 2015 lookup tables.
 */
static const double short_coefficients[] = {
    107.088548372709,    /* a0 */
    -0.699803588682573,  /* a1 */
    0.002027049404442,   /* a2 */
    -0.0000027237335169, /* a3 */
    0.0000000013804522,  /* a4 */
};

static const double long_coefficients[] = {
    366.792867978953,     /* b0 */
    -3.94414786764439,    /* b1 */
    0.020268372823463,    /* b2 */
    -0.0000541266871615,  /* b3 */
    0.000000072590202,    /* b4 */
    -0.0000000000387658,  /* b5 */
};

#define COUNT_OF(array) (sizeof(array) / sizeof((array)[0]))

/* Horner's rule, highest power first. */
static double evaluate(const double *coefficients, unsigned count, double x)
{
    double y = 0.0;
    unsigned i = count;
    while (i > 0) {
        i--;
        y = y * x + coefficients[i];
    }
    return y;
}

double ir_polynomial_cm(ir_model model, double adc)
{
    if (model == IR_MODEL_LONG) {
        return evaluate(long_coefficients, COUNT_OF(long_coefficients), adc);
    }
    return evaluate(short_coefficients, COUNT_OF(short_coefficients), adc);
}

unsigned ir_polynomial_table_mm(ir_model model, unsigned adc)
{
    return (unsigned)floor(10.0 * ir_polynomial_cm(model, (double)adc) + 0.5);
}
