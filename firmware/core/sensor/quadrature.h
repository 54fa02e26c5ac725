/*
 * Direction of one encoder tick.
 *
 * Each wheel encoder gives two signals 90 degrees apart, A and B. A is the
 * interrupt source; at its rising edge the other signal, B, tells the
 * direction (seed 5.2.3). The sensor unit has two encoder connectors, named
 * after the schematic's nets: WHEEL_ENC_L (A on INT0, B on PB0) and
 * WHEEL_ENC_R (A on INT1, B on PB1). Both reach the chip through inverting
 * gates, and the two encoders face each other, so their senses are mirror
 * images: driving forward, B is low at a rising edge of A on WHEEL_ENC_L
 * and high on WHEEL_ENC_R (the 2015 code: L counts -1 when B is high, R
 * counts +1). Which wheel each connector's encoder sits on is the
 * harness's business (encoder_wiring.h).
 */
#ifndef RONNY_QUADRATURE_H
#define RONNY_QUADRATURE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { SENSOR_WHEEL_LEFT = 0, SENSOR_WHEEL_RIGHT = 1, SENSOR_WHEEL_COUNT = 2 } sensor_wheel;

typedef enum {
    SENSOR_ENCODER_L = 0, /* connector WHEEL_ENC_L: INT0, PB0 */
    SENSOR_ENCODER_R = 1, /* connector WHEEL_ENC_R: INT1, PB1 */
    SENSOR_ENCODER_COUNT = 2
} sensor_encoder;

/* +1 when the wheel turned forward, -1 when backward, for an edge of A on
 * a connector after which A reads a_level and B reads b_level (any
 * non-zero is high). */
int8_t quadrature_direction(sensor_encoder encoder, uint8_t a_level, uint8_t b_level);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_QUADRATURE_H */
