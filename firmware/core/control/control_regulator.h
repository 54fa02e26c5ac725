/*
 * The PD wall regulator of 2015 system section 3, its equations (2)-(6).
 *
 * Sampled once per sensor message (0x40, Ts = 40 ms):
 *   xv = mean of the two left sensors, xh = mean of the two right sensors (3)
 *   a side is unusable when one of its sensors reads more than 300 mm or the
 *   magnitude of that sensor's derivative (its change since the previous
 *   message divided by Ts) exceeds 350 mm/s
 *   e  = xv - xh | xv - 140 | 140 - xh | 0          (both | left | right | none) (4)
 *   de = dxv + dxh | 2 dxv | 2 dxh | 0                                          (5)
 * Sign convention of (5): dxv is d(xv)/dt and dxh is -d(xh)/dt, the rate at
 * which the right side's term of e changes. With that reading (5) is the
 * derivative of (4) in every case; read literally (dxh = +d(xh)/dt) a pure
 * sideways drift would give de = 0 with both walls and the wrong sign with
 * only the right wall.
 *
 * Evaluated at every 500 Hz tick with the current PWM speed v (6):
 *   u = floor((KP e + KD de) / 65536), limited to [-v/2, v/2]
 * e in mm, de in mm/s, u in PWM steps: the 2015 fixed point, a right shift
 * of 16, so KP 3200 and KD 4640 give exactly the 2015 loop gain (0.0488
 * PWM per mm, 0.0708 PWM per mm/s). Positive u is taken off the left motor
 * (the robot is right of the centre line and turns left), negative u off
 * the right motor.
 */
#ifndef CONTROL_REGULATOR_H
#define CONTROL_REGULATOR_H

#include <stdint.h>

#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CONTROL_REGULATOR_SAMPLE_MS 40         /* Ts: the sensor unit's 25 Hz */
#define CONTROL_REGULATOR_MAX_SIDE_MM 300      /* above: the side is unusable */
#define CONTROL_REGULATOR_MAX_RATE_MM_S 350    /* above: the side is unusable */
#define CONTROL_REGULATOR_CENTRE_MM 140        /* edge to wall, centred in 400 mm */
#define CONTROL_REGULATOR_SHIFT 16             /* fixed point of KP, KD: >> 16 */

/* The 2015 defaults; on the wire one byte in units of RONNY_GAIN_UNIT. */
#define CONTROL_KP_DEFAULT 3200u
#define CONTROL_KD_DEFAULT 4640u

#define CONTROL_SIDE_LEFT 0x01u
#define CONTROL_SIDE_RIGHT 0x02u

typedef struct {
    uint16_t kp;
    uint16_t kd;
    uint16_t previous_mm[4]; /* last side readings (sensor order of 0x40) */
    uint8_t has_previous;
    uint8_t usable_sides;    /* CONTROL_SIDE_* of the last sample */
    int16_t error_mm;        /* e */
    int16_t error_rate_mm_s; /* de */
} control_regulator;

void control_regulator_init(control_regulator *regulator);

/* One sensor message: updates usable_sides, e and de. */
void control_regulator_sample(control_regulator *regulator,
                              const uint16_t distances_mm[RONNY_IR_COUNT]);

/* The same for a sample taken elapsed_ms after the previous one, not Ts:
 * the ground station, which sees only the readings the communication unit
 * relays, computes the regulator's e with this very code (the rates are
 * then taken over the relay's interval). elapsed_ms 0 takes no rate, as
 * for the first sample. control_regulator_sample is this with Ts. */
void control_regulator_sample_after(control_regulator *regulator,
                                    const uint16_t distances_mm[RONNY_IR_COUNT],
                                    uint16_t elapsed_ms);

/* u for the current PWM speed v (equation 6). */
int16_t control_regulator_output(const control_regulator *regulator, uint8_t speed);

/* KP / KD from the wire byte: gain = byte * 32. */
void control_regulator_set_kp_byte(control_regulator *regulator, uint8_t value);
void control_regulator_set_kd_byte(control_regulator *regulator, uint8_t value);

/* Forgets the previous sample, so the next derivative is not taken across
 * a gap (after standing still or rotating in place). */
void control_regulator_restart(control_regulator *regulator);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_REGULATOR_H */
