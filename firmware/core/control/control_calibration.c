/* The control unit's calibration fields: defaults and ranges; see
 * control_calibration.h. */
#include "core/control/control_calibration.h"

#include "core/control/control_drive.h"
#include "core/control/control_motion.h"

/* Field f at index f - 1. */
#define CONTROL_CAL_AT(ident) [RONNY_CONTROL_CAL_##ident - 1]

static const int16_t control_defaults[RONNY_CONTROL_CAL_COUNT] = {
    CONTROL_CAL_AT(ROTATION_UNITS_PER_DEGREE) = CONTROL_ROTATION_UNITS_PER_DEGREE_256,
    CONTROL_CAL_AT(BRAKE_MM_PER_100_PWM) = CONTROL_BRAKE_DISTANCE_MM_PER_100_PWM,
    CONTROL_CAL_AT(BRAKE_LEAD_MM) = CONTROL_BRAKE_LEAD_MM,
    CONTROL_CAL_AT(ROTATE_BRAKE_DEG_PER_100_PWM) = CONTROL_ROTATE_BRAKE_DEG_PER_100_PWM,
    CONTROL_CAL_AT(ARC_LAG_MM) = CONTROL_ARC_LAG_MM,
    CONTROL_CAL_AT(MOTOR_TRIM) = CONTROL_TRIM_DEFAULT,
    CONTROL_CAL_AT(START_PRESSED_LEVEL) = CONTROL_START_PRESSED_LEVEL,
};

/* Ranges that keep the fixed-point arithmetic inside its widths and the
 * robot able to move: half to twice a unit per degree; a brake lead
 * shorter than half a square; an arc lag shorter than the arc's radius. */
static const calibration_range control_ranges[RONNY_CONTROL_CAL_COUNT] = {
    CONTROL_CAL_AT(ROTATION_UNITS_PER_DEGREE) = {128, 512},
    CONTROL_CAL_AT(BRAKE_MM_PER_100_PWM) = {0, 100},
    CONTROL_CAL_AT(BRAKE_LEAD_MM) = {0, CONTROL_SQUARE_MM / 2},
    CONTROL_CAL_AT(ROTATE_BRAKE_DEG_PER_100_PWM) = {0, 90},
    CONTROL_CAL_AT(ARC_LAG_MM) = {0, CONTROL_ARC_RADIUS_MM - 1},
    CONTROL_CAL_AT(MOTOR_TRIM) = {-128, 127},
    CONTROL_CAL_AT(START_PRESSED_LEVEL) = {0, 1},
};

const calibration_layout control_calibration_layout = {
    (uint8_t)RONNY_CONTROL_CAL_COUNT, control_defaults, control_ranges, ronny_pack_control_calibration};

int16_t control_calibration_default(ronny_control_calibration_field field)
{
    return control_defaults[field - 1];
}

int16_t control_calibration_get(const calibration_block *block, ronny_control_calibration_field field)
{
    return block ? calibration_value(block, (uint8_t)field) : control_calibration_default(field);
}
