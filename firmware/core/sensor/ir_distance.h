/*
 * IR sensor reading (10-bit ADC value) to distance in millimetres.
 *
 * The conversion is a table lookup. The tables are generated at build time
 * by ir_table_generator from the seed's two fitted polynomials
 * (ir_polynomial.c, the only place the coefficients are written) and live in
 * flash on the chip (see flash_table.h).
 */
#ifndef RONNY_IR_DISTANCE_H
#define RONNY_IR_DISTANCE_H

#include <stdint.h>

#include "flash_table.h"
#include "ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Highest value of the 10-bit ADC. */
#define IR_ADC_MAX 1023u

/* The two sensor models: GP2Y0A21 for sensors 1-4 (the four side sensors),
 * GP2Y0A02YK for sensor 5 (front). */
typedef enum {
    IR_MODEL_SHORT = 0, /* 71..304 mm */
    IR_MODEL_LONG = 1,  /* 148..891 mm */
    IR_MODEL_COUNT = 2
} ir_model;

/* Measuring range of each model, in mm (the seed's section 5.2.2). */
#define IR_SHORT_MIN_MM 71u
#define IR_SHORT_MAX_MM 304u
#define IR_LONG_MIN_MM 148u
#define IR_LONG_MAX_MM 891u

/*
 * One model's table: values[x] is the distance for ADC value x, 0..1023,
 * already classified: RONNY_IR_BELOW_RANGE where the polynomial gives less
 * than the model's minimum, RONNY_IR_ABOVE_RANGE where it gives more than
 * the maximum, else the polynomial rounded to whole mm. Every ADC value is
 * classified on its own because the seed's polynomials are not monotonic
 * over the whole ADC range (docs/firmware.md). Generated into ir_tables.c.
 */
#define IR_TABLE_LENGTH (IR_ADC_MAX + 1u)

extern const uint16_t ir_table_short[IR_TABLE_LENGTH] RONNY_FLASH_STORAGE;
extern const uint16_t ir_table_long[IR_TABLE_LENGTH] RONNY_FLASH_STORAGE;

/* The model of a sensor position in 0x40 order (ronny_ir_sensor): the front
 * sensor is sensor 5, the four side sensors are sensors 1-4. */
ir_model ir_model_of_sensor(ronny_ir_sensor sensor);

/* Distance in mm for an ADC reading (the table entry). A value above
 * IR_ADC_MAX cannot come from a 10-bit ADC; it is read as IR_ADC_MAX. */
uint16_t ir_distance_mm(ir_model model, uint16_t adc);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_IR_DISTANCE_H */
