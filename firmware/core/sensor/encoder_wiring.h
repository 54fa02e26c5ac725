/*
 * Which wheel each encoder connector's encoder sits on: a fact of the
 * robot's harness, shared by the firmware (which turns ticks into odometry)
 * and the simulator's world (which wires its wheels the same way).
 *
 * On the 2015 robot the encoder pair is crossed relative to the motor and IR
 * names: the 2015 code's left turn (left motor backward, right motor
 * forward) ends when (WHEEL_ENC_L count - WHEEL_ENC_R count) has risen,
 * although both counts rise when driving forward; that is only possible if
 * the WHEEL_ENC_L encoder turns with the right wheel. docs/bring-up.md
 * says how to check it on a robot: turn left and read the sign of 0x41's
 * rotation; if it is negative, write the calibration's encoders_crossed 0.
 * SENSOR_ENCODERS_CROSSED is the nominal robot's harness: the simulated
 * world's wiring and the calibration's default.
 */
#ifndef RONNY_ENCODER_WIRING_H
#define RONNY_ENCODER_WIRING_H

#include "core/sensor/quadrature.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1: WHEEL_ENC_L is on the right wheel and WHEEL_ENC_R on the left one. */
#define SENSOR_ENCODERS_CROSSED 1

/* The wheel of an encoder connector on a harness crossed (1) or not (0). */
static inline sensor_wheel sensor_encoder_wheel_wired(sensor_encoder encoder, int crossed)
{
    int left_connector = encoder == SENSOR_ENCODER_L;
    return (left_connector != (crossed != 0)) ? SENSOR_WHEEL_LEFT : SENSOR_WHEEL_RIGHT;
}

/* The same on the nominal harness. */
static inline sensor_wheel sensor_encoder_wheel(sensor_encoder encoder)
{
    return sensor_encoder_wheel_wired(encoder, SENSOR_ENCODERS_CROSSED);
}

/* The connector of the encoder on a wheel (the inverse of the above). */
static inline sensor_encoder sensor_wheel_encoder(sensor_wheel wheel)
{
    int left_wheel = wheel == SENSOR_WHEEL_LEFT;
    return (left_wheel != SENSOR_ENCODERS_CROSSED) ? SENSOR_ENCODER_L : SENSOR_ENCODER_R;
}

#ifdef __cplusplus
}
#endif

#endif /* RONNY_ENCODER_WIRING_H */
