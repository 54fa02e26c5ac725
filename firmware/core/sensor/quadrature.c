#include "core/sensor/quadrature.h"

int8_t quadrature_direction(sensor_encoder encoder, uint8_t a_level, uint8_t b_level)
{
    /* WHEEL_ENC_L forward: A and B differ right after an edge of A. */
    int differ = (a_level != 0) != (b_level != 0);
    int forward = encoder == SENSOR_ENCODER_R ? !differ : differ;
    return forward ? 1 : -1;
}
