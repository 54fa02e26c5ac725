/*
 * The sensor unit's calibration (core/calibration/calibration_block.h): the
 * facts of one robot the sensor unit would otherwise take from compile-time
 * constants. The fields are the protocol table's
 * RONNY_SENSOR_CALIBRATION_FIELDS; their defaults are exactly those
 * constants, so a robot with a blank or damaged EEPROM reports as before.
 *
 *   distance_per_tick    ODOMETRY_DISTANCE_PER_TICK_256 (90): the robot's
 *                        centre travel per tick of one wheel, 1/256 mm
 *   right_front_on_adc3  0 (2015 system section 7.1): 1 reads the right
 *                        front sensor on ADC3 and the right rear on ADC2
 *   encoders_crossed     SENSOR_ENCODERS_CROSSED (1): WHEEL_ENC_L is on the
 *                        right wheel (encoder_wiring.h)
 *   tape_threshold       REFLECTANCE_THRESHOLD_256 (128): where the tape
 *                        reference sits between the floor's reading and
 *                        5 V, in 1/256 (reflectance.h)
 *   ir_<sensor>_offset   0: ADC counts added to the sensor's reading
 *   ir_<sensor>_scale    1024: the reading's factor, in 1/1024, applied
 *                        before the offset; the corrected reading is then
 *                        looked up on the model's curve (ir_distance.h).
 *                        A sensor whose output is 5 % weak reads as the
 *                        nominal one with scale 1075 (1024 / 0.95).
 *   rotation_per_tick    ODOMETRY_ROTATION_PER_TICK_256 (165): the body's
 *                        turn per tick of one wheel, 1/256 degree, so that
 *                        0x41's rotation is in true degrees for the control
 *                        unit and the station alike. A robot that turns
 *                        0.857 degree where the nominal one counts 1 (the
 *                        2015-measured profile) writes 141. (The control
 *                        unit's rotation_units_per_degree does the same for
 *                        the control unit alone, behind a sensor unit that
 *                        cannot be calibrated, as the 2015 one.)
 */
#ifndef RONNY_SENSOR_CALIBRATION_H
#define RONNY_SENSOR_CALIBRATION_H

#include <stdint.h>

#include "core/calibration/calibration_block.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* IR corrections that change nothing: scale 1 (in 1/1024), offset 0. */
#define SENSOR_IR_SCALE_ONE 1024
#define SENSOR_IR_OFFSET_NONE 0

extern const calibration_layout sensor_calibration_layout;

/* A field's value in use (field 1..RONNY_SENSOR_CAL_COUNT). */
int16_t sensor_calibration_get(const calibration_block *block, ronny_sensor_calibration_field field);

/* The offset and scale fields of a sensor (0x40 order). */
ronny_sensor_calibration_field sensor_calibration_ir_offset(ronny_ir_sensor sensor);
ronny_sensor_calibration_field sensor_calibration_ir_scale(ronny_ir_sensor sensor);

/* A 10-bit ADC reading corrected by a sensor's offset and scale (rounded,
 * clamped to 0..IR_ADC_MAX). */
uint16_t sensor_calibration_correct_ir(const calibration_block *block, ronny_ir_sensor sensor, uint16_t adc);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_SENSOR_CALIBRATION_H */
