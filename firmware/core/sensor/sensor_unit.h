/*
 * The sensor unit's behaviour, free of hardware: five IR distance sensors,
 * two wheel encoders and the floor reflectance sensor, reported on the bus.
 *
 * Inputs are step functions; outputs go through sensor_unit_outputs. The
 * chip's interrupts and main loop (firmware/avr/sensor) and the simulator
 * (firmware/sim) call exactly these functions. The core never reads a clock:
 * time comes in as now_ms (milliseconds, free running, wrap-around safe).
 *
 *   sensor_unit_samples_due / sensor_unit_samples   25 Hz ADC set -> 0x40
 *                                                   (scheduled by adc_rounds.h)
 *   sensor_unit_encoder_edge                        each tick -> 0x41 every 5
 *   sensor_unit_comparator                          tape edge -> 0x42
 *   sensor_unit_bus_frame                           0xD0 -> calibrate, 0x70;
 *                                                   0xD2, 0xD3 -> 0x71
 *
 * The tape sensor is calibrated once at power-on, with the first ADC round,
 * and again on every 0xD0 (reflectance.h).
 *
 * The robot's own facts (sensor_calibration.h) come from the calibration
 * block in EEPROM: sensor_unit_attach_eeprom loads it (defaults until then,
 * and when it is blank or damaged, which a 0x71 read-back of the block then
 * tells the PC). 0xD2 writes a field and answers with the read-back of what
 * the EEPROM now holds; 0xD3 asks for every field. A write takes effect at
 * once.
 */
#ifndef RONNY_SENSOR_UNIT_H
#define RONNY_SENSOR_UNIT_H

#include <stdint.h>

#include "core/bus/bus_frame.h"
#include "core/calibration/calibration_block.h"
#include "core/sensor/encoder_wiring.h"
#include "core/sensor/ir_distance.h"
#include "core/sensor/ir_filter.h"
#include "core/sensor/odometry.h"
#include "core/sensor/quadrature.h"
#include "core/sensor/reflectance.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* IR sampling period: 25 Hz, the sensors' own update rate. */
#define SENSOR_SAMPLE_PERIOD_MS 40u

/* What the unit drives. bus_send gets complete frames with their address
 * (bus_address_for_header); set_reference_pwm the reflectance reference's
 * PWM duty (0..255). */
typedef struct {
    void *context;
    bus_send_fn bus_send;
    void (*set_reference_pwm)(void *context, uint8_t duty);
} sensor_unit_outputs;

/* One sampling round: every ADC value is 10-bit (0..1023). */
typedef struct {
    /* ADC0..ADC4: the 0x40 order when the right front sensor is on ADC2
     * (the calibration's right_front_on_adc3 0; with 1 the unit swaps the
     * right pair) */
    uint16_t ir_adc[RONNY_IR_COUNT];
    uint16_t reflectance_adc;        /* the tape sensor's voltage */
} sensor_samples;

typedef struct {
    uint32_t sensor_messages;   /* 0x40 handed to the bus */
    uint32_t odometry_messages; /* 0x41 handed to the bus */
    uint32_t tape_messages;     /* 0x42 handed to the bus */
    uint32_t calibrations;      /* 0xD0 handled, 0x70 answered (not the power-on one) */
    uint32_t calibration_writes; /* 0xD2 handled (whatever their status) */
    uint32_t send_failures;     /* frames the bus driver refused */
    uint32_t frames_ignored;    /* bus frames not meant for this unit or malformed */
} sensor_unit_counters;

typedef struct {
    sensor_unit_outputs out;
    ir_filter filter;
    odometry odo;
    reflectance refl;
    uint32_t next_sample_ms; /* when the next 25 Hz round is due */
    uint16_t last_mm[RONNY_IR_COUNT]; /* the distances of the last 0x40 */
    sensor_unit_counters counters;
    calibration_block calibration;
} sensor_unit;

/* Starts the unit at time now_ms: sets the reference PWM to its default
 * (until the first round calibrates it) and makes the first sampling round
 * due at once. outputs is copied. */
void sensor_unit_init(sensor_unit *unit, const sensor_unit_outputs *outputs, uint32_t now_ms);

/* The unit's EEPROM (copied): loads the calibration from it (after init,
 * before the first input). Without it the unit runs on the defaults. */
void sensor_unit_attach_eeprom(sensor_unit *unit, const calibration_eeprom *eeprom);

/* 1 when a sampling round is due at now_ms. Rounds are on a fixed 40 ms
 * grid from init, so late rounds do not make the rate drift. */
int sensor_unit_samples_due(const sensor_unit *unit, uint32_t now_ms);

/* One sampling round (call it when due): filters and converts the IR
 * values, sends 0x40 by general call, and keeps the reflectance reading for
 * calibration. Moves the grid to the next round after now_ms. */
void sensor_unit_samples(sensor_unit *unit, const sensor_samples *samples, uint32_t now_ms);

/* An edge of channel A on an encoder connector (one tick); a_level and
 * b_level are the two channels read right after the edge (quadrature.h).
 * The connector's wheel comes from encoder_wiring.h. Sends 0x41 after
 * ODOMETRY_TICKS_PER_MESSAGE ticks of either wheel. */
void sensor_unit_encoder_edge(sensor_unit *unit, sensor_encoder encoder, uint8_t a_level,
                              uint8_t b_level, uint32_t now_ms);

/* The analog comparator's level: 1 when the tape sensor is above the
 * reference (on tape). Call on every comparator interrupt (or poll); sends
 * 0x42 on a new tape edge (reflectance.h). */
void sensor_unit_comparator(sensor_unit *unit, uint8_t above_reference, uint32_t now_ms);

/* A complete frame arrived on the bus (frame[0] is the header). 0xD0
 * calibrates the tape sensor and answers 0x70; 0xD2 and 0xD3 are the
 * calibration block's write and request (0x71 answers); anything else is
 * ignored and counted. */
void sensor_unit_bus_frame(sensor_unit *unit, const uint8_t *frame, uint8_t length,
                           uint32_t now_ms);

/* The distances (mm) of the last 0x40, in 0x40 order. */
const uint16_t *sensor_unit_last_distances(const sensor_unit *unit);

/* The calibration in use. */
const calibration_block *sensor_unit_calibration(const sensor_unit *unit);

/* The reference duty now in use. */
uint8_t sensor_unit_reference_duty(const sensor_unit *unit);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_SENSOR_UNIT_H */
