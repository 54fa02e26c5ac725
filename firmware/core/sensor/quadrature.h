/*
 * Direction of one encoder tick.
 *
 * Each wheel encoder gives two signals 90 degrees apart, A and B. A is the
 * interrupt source; on its edge the other signal, B, tells the direction
 * (seed 5.2.3). Driving forward, A leads B on the left wheel: at a rising
 * edge of A, B is low; at a falling edge of A, B is high. The two encoders
 * face each other (they sit back to back between the motors), so the right
 * wheel sees the mirror image: driving forward, B is high at a rising edge
 * of A.
 */
#ifndef RONNY_QUADRATURE_H
#define RONNY_QUADRATURE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { SENSOR_WHEEL_LEFT = 0, SENSOR_WHEEL_RIGHT = 1, SENSOR_WHEEL_COUNT = 2 } sensor_wheel;

/* +1 when the wheel turned forward, -1 when backward, for an edge of A
 * after which A reads a_level and B reads b_level (any non-zero is high). */
int8_t quadrature_direction(sensor_wheel wheel, uint8_t a_level, uint8_t b_level);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_QUADRATURE_H */
