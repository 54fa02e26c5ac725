/* The PD wall regulator (2015 system section 3); see control_regulator.h. */
#include "core/control/control_regulator.h"

void control_regulator_init(control_regulator *regulator)
{
    regulator->kp = CONTROL_KP_DEFAULT;
    regulator->kd = CONTROL_KD_DEFAULT;
    control_regulator_restart(regulator);
}

void control_regulator_restart(control_regulator *regulator)
{
    for (uint8_t i = 0; i < 4u; ++i) {
        regulator->previous_mm[i] = 0;
    }
    regulator->has_previous = 0;
    regulator->usable_sides = 0;
    regulator->error_mm = 0;
    regulator->error_rate_mm_s = 0;
}

/* Derivative of one sensor (2): change since the previous message over the
 * time between them (Ts on the robot), in mm/s. With Ts = 40 ms the
 * division is exact: the change times 25. */
static int32_t sensor_rate(const control_regulator *regulator, const uint16_t *now_mm,
                           uint8_t sensor, uint16_t elapsed_ms)
{
    if (!regulator->has_previous || elapsed_ms == 0u) {
        return 0;
    }
    return ((int32_t)now_mm[sensor] - (int32_t)regulator->previous_mm[sensor]) * 1000 /
           (int32_t)elapsed_ms;
}

static int sensor_usable(const control_regulator *regulator, const uint16_t *now_mm,
                         uint8_t sensor, uint16_t elapsed_ms)
{
    int32_t rate = sensor_rate(regulator, now_mm, sensor, elapsed_ms);
    if (rate < 0) {
        rate = -rate;
    }
    return now_mm[sensor] <= CONTROL_REGULATOR_MAX_SIDE_MM &&
           rate <= CONTROL_REGULATOR_MAX_RATE_MM_S;
}

void control_regulator_sample(control_regulator *regulator,
                              const uint16_t distances_mm[RONNY_IR_COUNT])
{
    control_regulator_sample_after(regulator, distances_mm, CONTROL_REGULATOR_SAMPLE_MS);
}

void control_regulator_sample_after(control_regulator *regulator,
                                    const uint16_t distances_mm[RONNY_IR_COUNT],
                                    uint16_t elapsed_ms)
{
    const uint8_t lr = RONNY_IR_LEFT_REAR, lf = RONNY_IR_LEFT_FRONT;
    const uint8_t rf = RONNY_IR_RIGHT_FRONT, rr = RONNY_IR_RIGHT_REAR;
    int left_ok = sensor_usable(regulator, distances_mm, lr, elapsed_ms) &&
                  sensor_usable(regulator, distances_mm, lf, elapsed_ms);
    int right_ok = sensor_usable(regulator, distances_mm, rf, elapsed_ms) &&
                   sensor_usable(regulator, distances_mm, rr, elapsed_ms);

    /* (3) and the side derivatives; dxh carries the sign of -xh in e. */
    int32_t xv = ((int32_t)distances_mm[lr] + distances_mm[lf]) / 2;
    int32_t xh = ((int32_t)distances_mm[rf] + distances_mm[rr]) / 2;
    int32_t dxv = (sensor_rate(regulator, distances_mm, lr, elapsed_ms) +
                   sensor_rate(regulator, distances_mm, lf, elapsed_ms)) / 2;
    int32_t dxh = -(sensor_rate(regulator, distances_mm, rf, elapsed_ms) +
                    sensor_rate(regulator, distances_mm, rr, elapsed_ms)) / 2;

    int32_t e = 0;
    int32_t de = 0;
    if (left_ok && right_ok) { /* (4), (5) */
        e = xv - xh;
        de = dxv + dxh;
    } else if (left_ok) {
        e = xv - CONTROL_REGULATOR_CENTRE_MM;
        de = 2 * dxv;
    } else if (right_ok) {
        e = CONTROL_REGULATOR_CENTRE_MM - xh;
        de = 2 * dxh;
    }
    regulator->usable_sides = (uint8_t)((left_ok ? CONTROL_SIDE_LEFT : 0u) |
                                        (right_ok ? CONTROL_SIDE_RIGHT : 0u));
    /* Usable sides are at most 300 mm and 350 mm/s, so these fit. */
    regulator->error_mm = (int16_t)e;
    regulator->error_rate_mm_s = (int16_t)de;

    regulator->previous_mm[lr] = distances_mm[lr];
    regulator->previous_mm[lf] = distances_mm[lf];
    regulator->previous_mm[rf] = distances_mm[rf];
    regulator->previous_mm[rr] = distances_mm[rr];
    regulator->has_previous = 1;
}

/* value >> shift as an arithmetic shift: division rounding toward minus
 * infinity (C leaves >> of a negative number to the compiler). */
static int32_t floor_shift(int32_t value, uint8_t shift)
{
    int32_t divisor = (int32_t)1 << shift;
    int32_t quotient = value / divisor;
    return (value % divisor != 0 && value < 0) ? quotient - 1 : quotient;
}

int16_t control_regulator_output(const control_regulator *regulator, uint8_t speed)
{
    int32_t raw = (int32_t)regulator->kp * regulator->error_mm +
                  (int32_t)regulator->kd * regulator->error_rate_mm_s;
    int32_t u = floor_shift(raw, CONTROL_REGULATOR_SHIFT);
    int32_t limit = speed / 2;
    if (u > limit) {
        u = limit;
    } else if (u < -limit) {
        u = -limit;
    }
    return (int16_t)u;
}

void control_regulator_set_kp_byte(control_regulator *regulator, uint8_t value)
{
    regulator->kp = (uint16_t)(value * RONNY_GAIN_UNIT);
}

void control_regulator_set_kd_byte(control_regulator *regulator, uint8_t value)
{
    regulator->kd = (uint16_t)(value * RONNY_GAIN_UNIT);
}
