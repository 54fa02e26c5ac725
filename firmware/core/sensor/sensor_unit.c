#include "core/sensor/sensor_unit.h"

#include <string.h>

#include "core/bus/bus_address.h"
#include "core/calibration/calibration_replies.h"
#include "core/sensor/sensor_calibration.h"

/* Hands a packed frame to the bus driver (length 0: packing failed).
 * Returns 1 when the driver took it; counts the outcome either way. */
static int send_frame(sensor_unit *unit, const uint8_t *frame, size_t length,
                      uint32_t *sent_counter)
{
    int taken = 0;
    if (length > 0 && unit->out.bus_send != 0) {
        taken = unit->out.bus_send(unit->out.context, bus_address_for_header(frame[0]), frame,
                                   (uint8_t)length);
    }
    if (taken) {
        (*sent_counter)++;
    } else {
        unit->counters.send_failures++;
    }
    return taken;
}

static void apply_reference(sensor_unit *unit)
{
    if (unit->out.set_reference_pwm != 0) {
        unit->out.set_reference_pwm(unit->out.context, unit->refl.reference_duty);
    }
}

/* The calibrated values the odometry and the tape sensor keep themselves. */
static void apply_calibration(sensor_unit *unit)
{
    unit->odo.distance_per_tick_256 = sensor_calibration_get(&unit->calibration, RONNY_SENSOR_CAL_DISTANCE_PER_TICK);
    unit->odo.rotation_per_tick_256 = sensor_calibration_get(&unit->calibration, RONNY_SENSOR_CAL_ROTATION_PER_TICK);
    unit->refl.threshold_256 = (uint8_t)sensor_calibration_get(&unit->calibration, RONNY_SENSOR_CAL_TAPE_THRESHOLD);
}

static calibration_output calibration_out(const sensor_unit *unit)
{
    calibration_output out;
    out.bus_send = unit->out.bus_send;
    out.context = unit->out.context;
    return out;
}

static void send_calibration_replies(sensor_unit *unit)
{
    calibration_output out = calibration_out(unit);
    unit->counters.send_failures += calibration_send_pending(&unit->calibration, &out);
}

void sensor_unit_init(sensor_unit *unit, const sensor_unit_outputs *outputs, uint32_t now_ms)
{
    memset(unit, 0, sizeof *unit);
    unit->out = *outputs;
    ir_filter_init(&unit->filter);
    odometry_init(&unit->odo);
    reflectance_init(&unit->refl);
    calibration_init(&unit->calibration, &sensor_calibration_layout);
    apply_calibration(unit);
    unit->next_sample_ms = now_ms;
    apply_reference(unit);
}

void sensor_unit_attach_eeprom(sensor_unit *unit, const calibration_eeprom *eeprom)
{
    calibration_attach(&unit->calibration, eeprom);
    apply_calibration(unit);
    send_calibration_replies(unit);
}

int sensor_unit_samples_due(const sensor_unit *unit, uint32_t now_ms)
{
    /* Signed difference: "now is at or after the due time", across wraps. */
    return (int32_t)(now_ms - unit->next_sample_ms) >= 0;
}

/* Next point of the 40 ms grid after now_ms (skips rounds that were missed). */
static void advance_sample_grid(sensor_unit *unit, uint32_t now_ms)
{
    do {
        unit->next_sample_ms += SENSOR_SAMPLE_PERIOD_MS;
    } while ((int32_t)(now_ms - unit->next_sample_ms) >= 0);
}

/* The round's readings in 0x40 order: the right pair swapped when the
 * calibration says the right front sensor is on ADC3. */
static void sensors_in_order(const sensor_unit *unit, const sensor_samples *samples,
                             uint16_t adc[RONNY_IR_COUNT])
{
    memcpy(adc, samples->ir_adc, sizeof samples->ir_adc);
    if (sensor_calibration_get(&unit->calibration, RONNY_SENSOR_CAL_RIGHT_FRONT_ON_ADC3)) {
        adc[RONNY_IR_RIGHT_FRONT] = samples->ir_adc[RONNY_IR_RIGHT_REAR];
        adc[RONNY_IR_RIGHT_REAR] = samples->ir_adc[RONNY_IR_RIGHT_FRONT];
    }
}

void sensor_unit_samples(sensor_unit *unit, const sensor_samples *samples, uint32_t now_ms)
{
    uint16_t adc[RONNY_IR_COUNT];
    uint16_t mean_adc[RONNY_IR_COUNT];
    uint8_t frame[RONNY_LEN_SENSOR_READINGS];
    unsigned i;

    sensors_in_order(unit, samples, adc);
    ir_filter_add(&unit->filter, adc, mean_adc);
    for (i = 0; i < RONNY_IR_COUNT; i++) {
        uint16_t corrected = sensor_calibration_correct_ir(&unit->calibration, (ronny_ir_sensor)i, mean_adc[i]);
        unit->last_mm[i] = ir_distance_mm(ir_model_of_sensor((ronny_ir_sensor)i), corrected);
    }
    reflectance_sample(&unit->refl, samples->reflectance_adc);
    if (!unit->refl.calibrated) {
        /* Power-on calibration: silent, as in 2015 (only 0xD0 is answered). */
        reflectance_calibrate(&unit->refl);
        apply_reference(unit);
    }
    send_frame(unit, frame, ronny_pack_sensor_readings(frame, sizeof frame, unit->last_mm),
               &unit->counters.sensor_messages);
    send_calibration_replies(unit); /* the next pending read-back, one a round */
    advance_sample_grid(unit, now_ms);
}

void sensor_unit_encoder_edge(sensor_unit *unit, sensor_encoder encoder, uint8_t a_level,
                              uint8_t b_level, uint32_t now_ms)
{
    uint8_t frame[RONNY_LEN_ODOMETRY];
    int8_t distance_mm;
    int8_t rotation_deg;
    (void)now_ms; /* the message goes at once; time is part of the interface */

    if ((unsigned)encoder >= SENSOR_ENCODER_COUNT ||
        !odometry_tick(&unit->odo,
                       sensor_encoder_wheel_wired(encoder, sensor_calibration_get(&unit->calibration,
                                                                                   RONNY_SENSOR_CAL_ENCODERS_CROSSED)),
                       quadrature_direction(encoder, a_level, b_level))) {
        return;
    }
    odometry_take(&unit->odo, &distance_mm, &rotation_deg);
    if (!send_frame(unit, frame, ronny_pack_odometry(frame, sizeof frame, distance_mm, rotation_deg),
                    &unit->counters.odometry_messages)) {
        /* Not lost: it goes out with the next message. */
        odometry_give_back(&unit->odo, distance_mm, rotation_deg);
    }
}

void sensor_unit_comparator(sensor_unit *unit, uint8_t above_reference, uint32_t now_ms)
{
    uint8_t frame[RONNY_LEN_TAPE_FOUND];
    if (reflectance_comparator(&unit->refl, above_reference, now_ms)) {
        send_frame(unit, frame, ronny_pack_tape_found(frame, sizeof frame),
                   &unit->counters.tape_messages);
    }
}

static void calibrate(sensor_unit *unit)
{
    uint8_t frame[RONNY_LEN_TAPE_REFERENCE];
    uint8_t floor_reading = reflectance_calibrate(&unit->refl);
    apply_reference(unit);
    send_frame(unit, frame, ronny_pack_tape_reference(frame, sizeof frame, floor_reading),
               &unit->counters.calibrations);
}

void sensor_unit_bus_frame(sensor_unit *unit, const uint8_t *frame, uint8_t length,
                           uint32_t now_ms)
{
    ronny_message message;
    calibration_output out;
    (void)now_ms;
    if (frame == 0 || !ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message)) {
        unit->counters.frames_ignored++;
        return;
    }
    switch (message.id) {
    case RONNY_MSG_CALIBRATE_TAPE_SENSOR:
        calibrate(unit);
        break;
    case RONNY_MSG_WRITE_SENSOR_CALIBRATION:
        out = calibration_out(unit);
        unit->counters.calibration_writes++;
        unit->counters.send_failures += calibration_handle_write(
            &unit->calibration, message.u.calibration_write.field, message.u.calibration_write.value, &out);
        apply_calibration(unit);
        break;
    case RONNY_MSG_REQUEST_SENSOR_CALIBRATION:
        calibration_request_all(&unit->calibration);
        send_calibration_replies(unit);
        break;
    default:
        unit->counters.frames_ignored++;
        break;
    }
}

const uint16_t *sensor_unit_last_distances(const sensor_unit *unit)
{
    return unit->last_mm;
}

const calibration_block *sensor_unit_calibration(const sensor_unit *unit)
{
    return &unit->calibration;
}

uint8_t sensor_unit_reference_duty(const sensor_unit *unit)
{
    return unit->refl.reference_duty;
}
