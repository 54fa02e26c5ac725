#include "quadrature.h"

int8_t quadrature_direction(sensor_wheel wheel, uint8_t a_level, uint8_t b_level)
{
    /* Left wheel forward: A and B differ right after an edge of A. */
    int differ = (a_level != 0) != (b_level != 0);
    int forward = wheel == SENSOR_WHEEL_RIGHT ? !differ : differ;
    return forward ? 1 : -1;
}
