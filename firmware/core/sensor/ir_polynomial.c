#include "ir_polynomial.h"

/*
 * The seed's equations (7) and (8): the only place these coefficients are
 * written. Lowest power first.
 */
static const double short_coefficients[] = {
    107.088548372709,    /* a0 */
    -0.699803588682573,  /* a1 */
    0.002027049404442,   /* a2 */
    -0.0000027237335169, /* a3 */
    0.000000013804522,   /* a4 */
};

static const double long_coefficients[] = {
    366.792867978953,    /* b0 */
    -3.94414786764439,   /* b1 */
    0.020268372823463,   /* b2 */
    -0.0000541266871615, /* b3 */
    0.000000072590202,   /* b4 */
    -0.000000000387658,  /* b5 */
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

double ir_polynomial_mm(ir_model model, double adc)
{
    if (model == IR_MODEL_LONG) {
        return evaluate(long_coefficients, COUNT_OF(long_coefficients), adc);
    }
    return evaluate(short_coefficients, COUNT_OF(short_coefficients), adc);
}

unsigned ir_model_min_mm(ir_model model)
{
    return model == IR_MODEL_LONG ? IR_LONG_MIN_MM : IR_SHORT_MIN_MM;
}

unsigned ir_model_max_mm(ir_model model)
{
    return model == IR_MODEL_LONG ? IR_LONG_MAX_MM : IR_SHORT_MAX_MM;
}
