/* The control unit's inputs, tick and views; see control_unit.h. */
#include "core/control/control_unit.h"

#include "core/calibration/calibration_replies.h"

static uint8_t leds_for(const control_unit *unit)
{
    if (unit->mode == CONTROL_MODE_MANUAL) {
        return CONTROL_LED_RED;
    }
    switch (unit->mission.state) {
    case CONTROL_MISSION_IDLE:
        return 0;
    case CONTROL_MISSION_DONE:
        return CONTROL_LED_GREEN | CONTROL_LED_RED;
    case CONTROL_MISSION_ABORTED:
        return CONTROL_LED_RED;
    default:
        return CONTROL_LED_GREEN;
    }
}

static void update_leds(control_unit *unit)
{
    uint8_t leds = leds_for(unit);
    if (leds != unit->leds) {
        unit->leds = leds;
        if (unit->io.set_leds) {
            unit->io.set_leds(unit->context, leds);
        }
    }
}

static void output_motors(control_unit *unit)
{
    if (unit->io.set_motors) {
        unit->io.set_motors(unit->context, unit->drive.left.pwm, unit->drive.left.direction,
                            unit->drive.right.pwm, unit->drive.right.direction);
    }
}

void control_init(control_unit *unit, const control_io *io, void *context)
{
    static const control_io no_outputs = {0, 0, 0, 0};
    unit->io = io ? *io : no_outputs;
    unit->context = context;
    unit->reporter.io = &unit->io;
    unit->reporter.context = context;
    unit->reporter.send_failures = 0;
    unit->mode = CONTROL_MODE_AUTONOMOUS;
    unit->mode_reported = 0;
    unit->now_ms = 0;
    for (uint8_t i = 0; i < RONNY_IR_COUNT; ++i) {
        unit->sensors_mm[i] = RONNY_IR_ABOVE_RANGE;
    }
    unit->has_sensors = 0;
    control_readings_init(&unit->readings);
    unit->ignored_frames = 0;
    unit->leds = 0xFFu; /* forces the first update */
    control_map_init(&unit->map);
    control_regulator_init(&unit->regulator);
    calibration_init(&unit->calibration, &control_calibration_layout);
    control_drive_init(&unit->drive);
    unit->drive.trim = (int8_t)control_calibration_get(&unit->calibration, RONNY_CONTROL_CAL_MOTOR_TRIM);
    control_motion_init(&unit->motion, &unit->calibration);
    control_manual_init(&unit->manual);
    control_mission_init(&unit->mission);
    control_map_resend_init(&unit->resend);
    control_stall_init(&unit->stall);
    control_phase_init(&unit->phase);
    control_start_watch_init(&unit->start);
    /* As in 2015 the servo gets no pulse until the claw is first opened. */
    unit->claw_pulse_us = CONTROL_CLAW_NO_PULSE;
    if (unit->io.set_claw) {
        unit->io.set_claw(unit->context, unit->claw_pulse_us);
    }
    output_motors(unit);
    update_leds(unit);
}

static calibration_output calibration_out(const control_unit *unit)
{
    calibration_output out;
    out.bus_send = unit->io.bus_send;
    out.context = unit->context;
    return out;
}

static void send_calibration_replies(control_unit *unit)
{
    calibration_output out = calibration_out(unit);
    unit->reporter.send_failures =
        (uint16_t)(unit->reporter.send_failures + calibration_send_pending(&unit->calibration, &out));
}

void control_attach_eeprom(control_unit *unit, const calibration_eeprom *eeprom)
{
    calibration_attach(&unit->calibration, eeprom);
    unit->drive.trim = (int8_t)control_calibration_get(&unit->calibration, RONNY_CONTROL_CAL_MOTOR_TRIM);
    send_calibration_replies(unit);
}

static void write_calibration(control_unit *unit, uint8_t field, int16_t value)
{
    calibration_output out = calibration_out(unit);
    unit->reporter.send_failures = (uint16_t)(unit->reporter.send_failures +
                                              calibration_handle_write(&unit->calibration, field, value, &out));
    if (field == RONNY_CONTROL_CAL_MOTOR_TRIM || field == RONNY_CALIBRATION_BLOCK_FIELD) {
        unit->drive.trim = (int8_t)control_calibration_get(&unit->calibration, RONNY_CONTROL_CAL_MOTOR_TRIM);
    }
}

static void sensor_readings(control_unit *unit, const ronny_message *message)
{
    uint8_t turning = unit->motion.kind == CONTROL_MOTION_ROTATE || unit->motion.kind == CONTROL_MOTION_ARC;
    control_readings_check(&unit->readings, message->u.distances_mm, turning, unit->sensors_mm);
    unit->has_sensors = 1;
    control_regulator_sample(&unit->regulator, unit->sensors_mm);
    control_motion_front(&unit->motion, unit->sensors_mm[RONNY_IR_FRONT]);
    control_motion_learn_heading(&unit->motion, &unit->regulator, &unit->drive);
    if (unit->motion.kind != CONTROL_MOTION_ARC) {
        /* On an arc the steering is the arc's, not the motors' mismatch. */
        control_balance_learn(&unit->drive, &unit->regulator);
    }
}

static void report_regulator(control_unit *unit)
{
    control_report_regulator(&unit->reporter, (uint8_t)(unit->regulator.kp / RONNY_GAIN_UNIT),
                             (uint8_t)(unit->regulator.kd / RONNY_GAIN_UNIT),
                             unit->drive.trim);
}

static void drive_command(control_unit *unit, uint8_t header, uint32_t now_ms)
{
    /* In autonomous mode the PC has no say over the motors. */
    if (unit->mode == CONTROL_MODE_MANUAL) {
        control_manual_command(&unit->manual, &unit->drive, header, now_ms);
    }
}

void control_bus_frame(control_unit *unit, const uint8_t *frame, uint8_t length,
                       uint32_t now_ms)
{
    ronny_message message;
    unit->now_ms = now_ms;
    if (!frame || !ronny_unpack(RONNY_DIALECT_STANDARD, frame, length, &message)) {
        ++unit->ignored_frames;
        return;
    }
    switch (message.id) {
    case RONNY_MSG_SENSOR_READINGS:
        sensor_readings(unit, &message);
        break;
    case RONNY_MSG_ODOMETRY:
        control_motion_odometry(&unit->motion, message.u.odometry.distance_mm,
                                message.u.odometry.rotation_deg);
        if (message.u.odometry.distance_mm != 0 || message.u.odometry.rotation_deg != 0) {
            control_stall_moved(&unit->stall, now_ms);
        }
        break;
    case RONNY_MSG_TAPE_FOUND:
        if (unit->mode == CONTROL_MODE_AUTONOMOUS) {
            control_mission_tape(unit, now_ms);
        }
        break;
    case RONNY_MSG_DRIVE_FORWARD:
    case RONNY_MSG_TURN_RIGHT:
    case RONNY_MSG_TURN_LEFT:
    case RONNY_MSG_DRIVE_BACKWARD:
    case RONNY_MSG_DRIVE_FORWARD_RIGHT:
    case RONNY_MSG_DRIVE_FORWARD_LEFT:
    case RONNY_MSG_STOP:
        drive_command(unit, frame[0], now_ms);
        break;
    case RONNY_MSG_SET_KP:
        control_regulator_set_kp_byte(&unit->regulator, message.u.value);
        report_regulator(unit);
        break;
    case RONNY_MSG_SET_KD:
        control_regulator_set_kd_byte(&unit->regulator, message.u.value);
        report_regulator(unit);
        break;
    case RONNY_MSG_SET_MOTOR_TRIM:
        unit->drive.trim = message.u.signed_value;
        report_regulator(unit);
        break;
    case RONNY_MSG_REQUEST_REGULATOR_SETTINGS:
        report_regulator(unit);
        break;
    case RONNY_MSG_REQUEST_MISSION_PHASE:
        control_phase_send(unit);
        break;
    case RONNY_MSG_WRITE_CONTROL_CALIBRATION:
        write_calibration(unit, message.u.calibration_write.field, message.u.calibration_write.value);
        break;
    case RONNY_MSG_REQUEST_CONTROL_CALIBRATION:
        calibration_request_all(&unit->calibration);
        send_calibration_replies(unit);
        break;
    default: /* a valid message, but not for the control unit */
        ++unit->ignored_frames;
        break;
    }
    control_phase_update(unit);
}

/* A running mission whose wheels are driven but do not turn stops. */
static void watch_stall(control_unit *unit, uint32_t now_ms)
{
    if (unit->mode != CONTROL_MODE_AUTONOMOUS || !control_mission_running(&unit->mission)) {
        control_stall_init(&unit->stall);
        return;
    }
    if (control_stall_tick(&unit->stall, &unit->drive, now_ms)) {
        control_mission_abort(unit, control_stall_reason(unit->sensors_mm));
    }
}

/* Readings it could not use go to the PC, at most once a second. */
static void report_implausible(control_unit *unit, uint32_t now_ms)
{
    uint8_t sensors = control_readings_due(&unit->readings, now_ms);
    if (sensors) {
        control_report_implausible(&unit->reporter, sensors);
        control_readings_reported(&unit->readings, now_ms);
    }
}

void control_tick(control_unit *unit, uint32_t now_ms)
{
    unit->now_ms = now_ms;
    report_implausible(unit, now_ms);
    send_calibration_replies(unit);
    int16_t u = 0;
    if (unit->mode == CONTROL_MODE_MANUAL) {
        control_manual_tick(&unit->manual, &unit->drive, now_ms);
    } else {
        control_motion_tick(&unit->motion, &unit->drive, now_ms);
        control_mission_tick(unit, now_ms);
        u = control_motion_steering(&unit->motion, &unit->regulator, &unit->drive);
        control_map_resend_tick(&unit->resend, &unit->map,
                                unit->mission.goal_found ? &unit->mission.goal : 0,
                                &unit->reporter, now_ms);
    }
    control_drive_tick(&unit->drive, u);
    watch_stall(unit, now_ms);
    output_motors(unit);
    update_leds(unit);
    control_phase_update(unit);
}

void control_start_button(control_unit *unit, uint32_t now_ms)
{
    unit->now_ms = now_ms;
    if (unit->mode != CONTROL_MODE_AUTONOMOUS) {
        return;
    }
    if (!control_mission_running(&unit->mission)) {
        control_report_autonomous(&unit->reporter);
        report_regulator(unit);
        control_map_resend_init(&unit->resend);
        control_stall_init(&unit->stall);
        control_mission_start(unit, now_ms);
        update_leds(unit);
        control_phase_update(unit);
    }
}

void control_start_button_reading(control_unit *unit, uint8_t pressed, uint32_t now_ms)
{
    if (control_start_watch_poll(&unit->start, pressed)) {
        control_start_button(unit, now_ms);
    }
}

void control_start_button_level(control_unit *unit, uint8_t level, uint32_t now_ms)
{
    int16_t pressed_level = control_calibration_get(&unit->calibration, RONNY_CONTROL_CAL_START_PRESSED_LEVEL);
    control_start_button_reading(unit, (uint8_t)((level ? 1 : 0) == pressed_level), now_ms);
}

void control_mode_switch(control_unit *unit, control_mode mode, uint32_t now_ms)
{
    unit->now_ms = now_ms;
    if (unit->mode_reported && unit->mode == (uint8_t)mode) {
        return;
    }
    int first_report = !unit->mode_reported;
    unit->mode_reported = 1;
    if (control_mission_running(&unit->mission)) {
        control_mission_abort(unit, CONTROL_ABORT_MANUAL_SWITCH);
        control_phase_update(unit); /* why it stopped, before the new mode */
    }
    unit->mode = (uint8_t)mode;
    control_mission_stand_by(unit);
    control_map_resend_init(&unit->resend);
    control_manual_init(&unit->manual);
    if (mode == CONTROL_MODE_MANUAL) {
        control_report_manual(&unit->reporter);
    } else {
        control_report_autonomous(&unit->reporter);
    }
    if (first_report) {
        report_regulator(unit);
    }
    output_motors(unit);
    update_leds(unit);
    control_phase_update(unit);
}

control_mission_state control_state(const control_unit *unit)
{
    return (control_mission_state)unit->mission.state;
}

control_mode control_current_mode(const control_unit *unit)
{
    return (control_mode)unit->mode;
}

control_coordinate control_position(const control_unit *unit)
{
    return unit->mission.position;
}

control_direction control_heading(const control_unit *unit)
{
    return (control_direction)unit->mission.heading;
}

int control_goal(const control_unit *unit, control_coordinate *goal)
{
    if (!unit->mission.goal_found) {
        return 0;
    }
    if (goal) {
        *goal = unit->mission.goal;
    }
    return 1;
}

control_cell control_map_cell(const control_unit *unit, control_coordinate at)
{
    return control_map_get(&unit->map, at);
}

control_motor_output control_left_motor(const control_unit *unit)
{
    return unit->drive.left;
}

control_motor_output control_right_motor(const control_unit *unit)
{
    return unit->drive.right;
}

uint16_t control_claw_pulse(const control_unit *unit)
{
    return unit->claw_pulse_us;
}

uint16_t control_kp(const control_unit *unit)
{
    return unit->regulator.kp;
}

uint16_t control_kd(const control_unit *unit)
{
    return unit->regulator.kd;
}

int8_t control_motor_trim(const control_unit *unit)
{
    return unit->drive.trim;
}

uint16_t control_ignored_frames(const control_unit *unit)
{
    return unit->ignored_frames;
}

uint16_t control_send_failures(const control_unit *unit)
{
    return unit->reporter.send_failures;
}

const calibration_block *control_calibration(const control_unit *unit)
{
    return &unit->calibration;
}
