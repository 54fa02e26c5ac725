/*
 * The control unit core: mission state machine, map, shortest paths, wall
 * regulator, motors, claw and manual mode, with no hardware in it.
 *
 * Whoever runs it (the ATmega1284P main, the simulator, the tests) owns one
 * control_unit, calls control_init with its outputs, and then feeds it:
 *
 *   control_bus_frame     a complete bus frame arrived (0x40 sensors,
 *                         0x41 odometry, 0x42 tape, 0xC1..0xCC from the PC)
 *   control_tick          every 2 ms (500 Hz): ramp, regulator output,
 *                         motion, mission and the manual dead-man
 *   control_start_button_reading  the start button's pin, every tick
 *                         (control_start_watch.h: a press whenever it
 *                         comes, also one held at power-on)
 *   control_start_button_level    the same as PD0's level: the calibrated
 *                         start_pressed_level says which level is pressed
 *   control_start_button  a press (the simulator's and the tests' button)
 *   control_mode_switch   the auto/manual switch position (call once after
 *                         init and on every change)
 *
 * All calls come from one context (the main loop on the chip); nothing in
 * the core reads a clock, sleeps or allocates, so a run is deterministic
 * given its inputs. Outputs go through control_io (control_io.h).
 *
 * Sensor geometry the core assumes (2015 system sections 3 and 4.2): side
 * sensors read 140 mm each when the robot is centred in a 400 mm corridor;
 * the front sensor sits 30 mm behind the axle, so it reads 230 mm at a
 * square's centre with a wall ahead; the tape sensor is at the axle and the
 * robot starts in the start area south of the start square (16,16), facing
 * north, behind the start tape. Odometry (0x41) rotation is
 * counter-clockwise positive, as in 2015 (the sensor unit sends right minus
 * left wheel ticks); the motion layer keeps a clockwise heading.
 *
 * Calibration (control_calibration.h): the unit starts on the defaults;
 * control_attach_eeprom loads its block from the EEPROM and, when the block
 * is blank or damaged, tells the PC (a 0x39 read-back of the block, status
 * blank/damaged/unknown_version). 0xCD writes a field (or field 0: all
 * back to the defaults) and answers with the read-back of what the EEPROM
 * now holds; 0xCE asks for every field. A written value takes effect at
 * once (the motor trim: at once and at every power-on).
 *
 * Regulator settings (0x36: KP, KD, trim) go to the PC after the first
 * switch position, at every mission start, after every 0xC7/0xC8/0xC9 and
 * in answer to 0xCA. The mission phase (0x37, control_phase.h) goes on
 * every change and in answer to 0xCC.
 *
 * Modes: the robot idles until the start button; in autonomous mode the
 * button starts the mission from the start square with a fresh map (0x31
 * is sent). The switch may be moved at any time: to manual stops the
 * motors, aborts a running mission (phase aborted_manual_switch, then
 * manual) and sends 0x32; PC drive commands are then obeyed with the 150 ms
 * dead-man. Back to autonomous sends 0x31 and waits for the start button
 * again. A mission whose wheels stop turning while driven (control_stall.h)
 * stops where it is (ABORTED); the start button begins a new one.
 */
#ifndef CONTROL_UNIT_H
#define CONTROL_UNIT_H

#include <stdint.h>

#include "core/calibration/calibration_block.h"
#include "core/control/control_balance.h"
#include "core/control/control_calibration.h"
#include "core/control/control_claw.h"
#include "core/control/control_compass.h"
#include "core/control/control_drive.h"
#include "core/control/control_flood_fill.h"
#include "core/control/control_io.h"
#include "core/control/control_manual.h"
#include "core/control/control_map.h"
#include "core/control/control_map_resend.h"
#include "core/control/control_motion.h"
#include "core/control/control_phase.h"
#include "core/control/control_readings.h"
#include "core/control/control_regulator.h"
#include "core/control/control_reports.h"
#include "core/control/control_route.h"
#include "core/control/control_stall.h"
#include "core/control/control_start_watch.h"
#include "core/control/mission/mission.h"
#include "protocol/ronny_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    CONTROL_MODE_AUTONOMOUS = 0,
    CONTROL_MODE_MANUAL = 1
} control_mode;

typedef struct control_unit {
    control_io io;
    void *context;
    control_reporter reporter;
    uint8_t mode;           /* control_mode, from the switch */
    uint8_t mode_reported;  /* 0 until the first switch position was sent */
    uint32_t now_ms;        /* time of the latest input */
    uint16_t sensors_mm[RONNY_IR_COUNT]; /* latest 0x40, unusable readings as above range */
    control_readings readings;
    uint8_t has_sensors;
    uint16_t ignored_frames; /* unknown, malformed or unexpected frames */
    uint16_t claw_pulse_us;
    uint8_t leds;
    control_map map;
    control_flood_fill flood;
    control_regulator regulator;
    control_drive drive;
    control_motion motion;
    control_manual manual;
    control_mission mission;
    control_map_resend resend;
    control_stall_watch stall;
    control_phase_report phase;
    control_start_watch start;
    calibration_block calibration;
} control_unit;

/* io is copied; a NULL io or NULL members mean "no such output". */
void control_init(control_unit *unit, const control_io *io, void *context);

/* The unit's EEPROM (copied): loads the calibration from it (after init,
 * before the first input). Without it the unit runs on the defaults. */
void control_attach_eeprom(control_unit *unit, const calibration_eeprom *eeprom);

/* A complete frame, frame[0] the header. Bad frames are counted, ignored. */
void control_bus_frame(control_unit *unit, const uint8_t *frame, uint8_t length,
                       uint32_t now_ms);

void control_tick(control_unit *unit, uint32_t now_ms);
void control_start_button(control_unit *unit, uint32_t now_ms);
/* One raw reading of the start button (1 pressed), every tick after init;
 * a completed press is control_start_button. */
void control_start_button_reading(control_unit *unit, uint8_t pressed, uint32_t now_ms);
/* One raw reading as the pin's level (0 low, 1 high), every tick after init. */
void control_start_button_level(control_unit *unit, uint8_t level, uint32_t now_ms);
void control_mode_switch(control_unit *unit, control_mode mode, uint32_t now_ms);

/* ---- Read-only views for the simulator, the tests and the LEDs ---------- */

control_mission_state control_state(const control_unit *unit);
control_mode control_current_mode(const control_unit *unit);
control_coordinate control_position(const control_unit *unit);
control_direction control_heading(const control_unit *unit);
/* 1 and *goal when the goal was found. */
int control_goal(const control_unit *unit, control_coordinate *goal);
control_cell control_map_cell(const control_unit *unit, control_coordinate at);
control_motor_output control_left_motor(const control_unit *unit);
control_motor_output control_right_motor(const control_unit *unit);
uint16_t control_claw_pulse(const control_unit *unit);
uint16_t control_kp(const control_unit *unit);
uint16_t control_kd(const control_unit *unit);
int8_t control_motor_trim(const control_unit *unit);
uint16_t control_ignored_frames(const control_unit *unit);
uint16_t control_send_failures(const control_unit *unit);
const calibration_block *control_calibration(const control_unit *unit);

#ifdef __cplusplus
}
#endif

#endif /* CONTROL_UNIT_H */
