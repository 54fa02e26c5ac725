/* The sensor unit's calibration fields: defaults, ranges and the IR
 * correction; see sensor_calibration.h. */
#include "core/sensor/sensor_calibration.h"

#include "core/sensor/encoder_wiring.h"
#include "core/sensor/ir_distance.h"
#include "core/sensor/odometry.h"
#include "core/sensor/reflectance.h"

/* Field f at index f - 1. */
#define SENSOR_CAL_AT(ident) [RONNY_SENSOR_CAL_##ident - 1]
#define SENSOR_CAL_IR(position, offset, scale)                                                    \
    SENSOR_CAL_AT(IR_##position##_OFFSET) = offset, SENSOR_CAL_AT(IR_##position##_SCALE) = scale

static const int16_t sensor_defaults[RONNY_SENSOR_CAL_COUNT] = {
    SENSOR_CAL_AT(DISTANCE_PER_TICK) = ODOMETRY_DISTANCE_PER_TICK_256,
    SENSOR_CAL_AT(RIGHT_FRONT_ON_ADC3) = 0,
    SENSOR_CAL_AT(ENCODERS_CROSSED) = SENSOR_ENCODERS_CROSSED,
    SENSOR_CAL_AT(TAPE_THRESHOLD) = REFLECTANCE_THRESHOLD_256,
    SENSOR_CAL_IR(LEFT_REAR, SENSOR_IR_OFFSET_NONE, SENSOR_IR_SCALE_ONE),
    SENSOR_CAL_IR(LEFT_FRONT, SENSOR_IR_OFFSET_NONE, SENSOR_IR_SCALE_ONE),
    SENSOR_CAL_IR(RIGHT_FRONT, SENSOR_IR_OFFSET_NONE, SENSOR_IR_SCALE_ONE),
    SENSOR_CAL_IR(RIGHT_REAR, SENSOR_IR_OFFSET_NONE, SENSOR_IR_SCALE_ONE),
    SENSOR_CAL_IR(FRONT, SENSOR_IR_OFFSET_NONE, SENSOR_IR_SCALE_ONE),
    SENSOR_CAL_AT(ROTATION_PER_TICK) = ODOMETRY_ROTATION_PER_TICK_256,
};

/* A wheel from a third to nearly three times the nominal one; half to
 * twice the nominal turn per tick (a track from half to twice 62.5 mm); a tape
 * reference strictly between the floor and 5 V; IR corrections within a
 * fifth of the ADC's span and half to twice the nominal output (the
 * datasheets' spread is about a tenth). */
#define SENSOR_IR_RANGES(position)                                                                \
    SENSOR_CAL_AT(IR_##position##_OFFSET) = {-200, 200}, SENSOR_CAL_AT(IR_##position##_SCALE) = {512, 2048}

static const calibration_range sensor_ranges[RONNY_SENSOR_CAL_COUNT] = {
    SENSOR_CAL_AT(DISTANCE_PER_TICK) = {30, 250},
    SENSOR_CAL_AT(RIGHT_FRONT_ON_ADC3) = {0, 1},
    SENSOR_CAL_AT(ENCODERS_CROSSED) = {0, 1},
    SENSOR_CAL_AT(TAPE_THRESHOLD) = {1, 255},
    SENSOR_IR_RANGES(LEFT_REAR),
    SENSOR_IR_RANGES(LEFT_FRONT),
    SENSOR_IR_RANGES(RIGHT_FRONT),
    SENSOR_IR_RANGES(RIGHT_REAR),
    SENSOR_IR_RANGES(FRONT),
    SENSOR_CAL_AT(ROTATION_PER_TICK) = {83, 330},
};

const calibration_layout sensor_calibration_layout = {
    (uint8_t)RONNY_SENSOR_CAL_COUNT, sensor_defaults, sensor_ranges, ronny_pack_sensor_calibration};

int16_t sensor_calibration_get(const calibration_block *block, ronny_sensor_calibration_field field)
{
    return calibration_value(block, (uint8_t)field);
}

/* The table lists each sensor's offset and then its scale, in 0x40 order. */
#define SENSOR_CAL_CHECK_IR(position)                                                              \
    typedef char sensor_cal_check_##position[(RONNY_SENSOR_CAL_IR_##position##_OFFSET ==           \
                                                  RONNY_SENSOR_CAL_IR_LEFT_REAR_OFFSET + 2 * RONNY_IR_##position && \
                                              RONNY_SENSOR_CAL_IR_##position##_SCALE ==            \
                                                  RONNY_SENSOR_CAL_IR_##position##_OFFSET + 1)     \
                                                 ? 1                                               \
                                                 : -1];
SENSOR_CAL_CHECK_IR(LEFT_REAR)
SENSOR_CAL_CHECK_IR(LEFT_FRONT)
SENSOR_CAL_CHECK_IR(RIGHT_FRONT)
SENSOR_CAL_CHECK_IR(RIGHT_REAR)
SENSOR_CAL_CHECK_IR(FRONT)

ronny_sensor_calibration_field sensor_calibration_ir_offset(ronny_ir_sensor sensor)
{
    return (ronny_sensor_calibration_field)(RONNY_SENSOR_CAL_IR_LEFT_REAR_OFFSET + 2 * (int)sensor);
}

ronny_sensor_calibration_field sensor_calibration_ir_scale(ronny_ir_sensor sensor)
{
    return (ronny_sensor_calibration_field)(RONNY_SENSOR_CAL_IR_LEFT_REAR_SCALE + 2 * (int)sensor);
}

uint16_t sensor_calibration_correct_ir(const calibration_block *block, ronny_ir_sensor sensor, uint16_t adc)
{
    int32_t scale = sensor_calibration_get(block, sensor_calibration_ir_scale(sensor));
    int32_t offset = sensor_calibration_get(block, sensor_calibration_ir_offset(sensor));
    int32_t corrected = (((int32_t)adc * scale + SENSOR_IR_SCALE_ONE / 2) / SENSOR_IR_SCALE_ONE) + offset;
    if (corrected < 0) {
        return 0;
    }
    return corrected > (int32_t)IR_ADC_MAX ? (uint16_t)IR_ADC_MAX : (uint16_t)corrected;
}
