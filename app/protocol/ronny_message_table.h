/*
 * The Ronny message table: the one place where the wire protocol is defined.
 *
 * Every header constant, frame length, name, encoder, the decoder's lookup and
 * the table-driven tests are generated from the lists below (X-macros), so a
 * change here reaches the ground station and all three firmware units at once.
 *
 * Columns of each entry:
 *   IDENT    C identifier of the enums: RONNY_MSG_<IDENT>, RONNY_HDR_<IDENT>, RONNY_LEN_<IDENT>
 *   ident    the same in lower case, for functions: ronny_pack_<ident>
 *   HEADER   the header byte, bits XXYYZZZZ: XX sender, YY receiver, ZZZZ type
 *   NAME     the name used in JSON ("type") and in user interfaces
 *   FROM, TO module codes (CONTROL, SENSOR, COMM, PC); checked against the
 *            header bits at compile time
 *   PAYLOAD  the payload shape (see RONNY_PAYLOADS), which fixes the length
 *   CAST     DIRECT (to one unit) or BROADCAST (I2C general call to all units)
 *
 * Source: the 2015 message table, 2015 system sections 2.2 and 2.3 (and
 * docs/protocol.md).
 */
#ifndef RONNY_MESSAGE_TABLE_H
#define RONNY_MESSAGE_TABLE_H

/* Payload shapes: X(PAYLOAD, data bytes after the header). */
#define RONNY_PAYLOADS(X)                                                      \
    X(NONE, 0)          /* header only */                                      \
    X(COORDINATES, 2)   /* x, y: map matrix indices 0..32 */                   \
    X(DISTANCES, 10)    /* five uint16 mm, big-endian, see ronny_ir_sensor */  \
    X(ODOMETRY, 2)      /* int8 distance mm, int8 rotation degrees */          \
    X(DISTANCE_ONLY, 1) /* int8 distance mm (2015 dialect) */                  \
    X(BYTE, 1)          /* one unsigned byte */                                \
    X(SIGNED_BYTE, 1)   /* one signed byte */                                  \
    X(BUS_ERROR, 3)     /* 'E', 'L', unknown bus header (2015 dialect) */   \
    X(REGULATOR, 3)     /* KP byte, KD byte (units of 32), signed trim */      \
    X(BUS_HEALTH, 8)    /* four uint16 counters, big-endian */                 \
    X(MISSION_PHASE, 3) /* phase (RONNY_MISSION_PHASES), x, y: its square */  \
    X(CALIBRATION_WRITE, 3) /* field, int16 value (big-endian) */              \
    X(CALIBRATION, 5)   /* status, block version, field, int16 value */

/* Messages understood in every dialect. */
#define RONNY_MESSAGES_COMMON(X)                                                                     \
    X(POSITION, position, 0x30, "position", CONTROL, PC, COORDINATES, DIRECT)                                  \
    X(AUTONOMOUS_MODE, autonomous_mode, 0x31, "autonomous_mode", CONTROL, PC, NONE, DIRECT)                           \
    X(MANUAL_MODE, manual_mode, 0x32, "manual_mode", CONTROL, PC, NONE, DIRECT)                                   \
    X(MAPPED_SQUARE, mapped_square, 0x33, "mapped_square", CONTROL, PC, COORDINATES, DIRECT)                        \
    X(MAPPED_WALL, mapped_wall, 0x34, "mapped_wall", CONTROL, PC, COORDINATES, DIRECT)                            \
    X(MAPPED_GOAL, mapped_goal, 0x35, "mapped_goal", CONTROL, PC, COORDINATES, DIRECT)                            \
    X(SENSOR_READINGS, sensor_readings, 0x40, "sensor_readings", SENSOR, CONTROL, DISTANCES, BROADCAST)               \
    X(TAPE_FOUND, tape_found, 0x42, "tape_found", SENSOR, CONTROL, NONE, BROADCAST)                              \
    X(TAPE_REFERENCE, tape_reference, 0x70, "tape_reference", SENSOR, PC, BYTE, DIRECT)                              \
    X(SENSOR_RELAY, sensor_relay, 0xB0, "sensor_relay", COMM, PC, DISTANCES, DIRECT)                               \
    X(DRIVE_FORWARD, drive_forward, 0xC1, "drive_forward", PC, CONTROL, NONE, DIRECT)                               \
    X(TURN_RIGHT, turn_right, 0xC2, "turn_right", PC, CONTROL, NONE, DIRECT)                                     \
    X(TURN_LEFT, turn_left, 0xC3, "turn_left", PC, CONTROL, NONE, DIRECT)                                       \
    X(DRIVE_BACKWARD, drive_backward, 0xC4, "drive_backward", PC, CONTROL, NONE, DIRECT)                             \
    X(DRIVE_FORWARD_RIGHT, drive_forward_right, 0xC5, "drive_forward_right", PC, CONTROL, NONE, DIRECT)                   \
    X(DRIVE_FORWARD_LEFT, drive_forward_left, 0xC6, "drive_forward_left", PC, CONTROL, NONE, DIRECT)                     \
    X(SET_KP, set_kp, 0xC7, "set_kp", PC, CONTROL, BYTE, DIRECT)                                             \
    X(SET_KD, set_kd, 0xC8, "set_kd", PC, CONTROL, BYTE, DIRECT)                                             \
    X(SET_MOTOR_TRIM, set_motor_trim, 0xC9, "set_motor_trim", PC, CONTROL, SIGNED_BYTE, DIRECT)                      \
    X(CALIBRATE_TAPE_SENSOR, calibrate_tape_sensor, 0xD0, "calibrate_tape_sensor", PC, SENSOR, NONE, DIRECT) \
    X(PLAY_SOUND, play_sound, 0xD1, "play_sound", PC, SENSOR, BYTE, DIRECT)

/*
 * Messages of the 2015 documentation's table only (the default dialect),
 * with the ones this system adds to that table: the control unit's regulator
 * settings and the PC's request for them, the comm unit's bus health, the
 * PC's stop (manual mode brakes at once instead of waiting for the
 * dead-man; the 2015 robot had none), the control unit's mission phase
 * and the PC's request for it (the 2015 PC could only guess the phase),
 * the control unit's report of IR readings it could not use (BYTE: bit i
 * for sensor i in 0x40 order; firmware/core/control/control_readings.h),
 * and the calibration stored on the control and the sensor unit: for each
 * unit a write (one field, or field 0: the whole block back to the
 * defaults), a request, and the unit's read-back (RONNY_CALIBRATION_* below;
 * docs/protocol.md, docs/firmware.md#calibration-block).
 */
#define RONNY_MESSAGES_STANDARD(X)                                                                   \
    X(ODOMETRY, odometry, 0x41, "odometry", SENSOR, CONTROL, ODOMETRY, BROADCAST)                    \
    X(REGULATOR_SETTINGS, regulator_settings, 0x36, "regulator_settings", CONTROL, PC, REGULATOR, DIRECT) \
    X(BUS_HEALTH, bus_health, 0xB1, "bus_health", COMM, PC, BUS_HEALTH, DIRECT)                      \
    X(REQUEST_REGULATOR_SETTINGS, request_regulator_settings, 0xCA, "request_regulator_settings", PC, CONTROL, NONE, DIRECT) \
    X(STOP, stop, 0xCB, "stop", PC, CONTROL, NONE, DIRECT)                                           \
    X(MISSION_PHASE, mission_phase, 0x37, "mission_phase", CONTROL, PC, MISSION_PHASE, DIRECT)       \
    X(REQUEST_MISSION_PHASE, request_mission_phase, 0xCC, "request_mission_phase", PC, CONTROL, NONE, DIRECT) \
    X(IMPLAUSIBLE_READINGS, implausible_readings, 0x38, "implausible_readings", CONTROL, PC, BYTE, DIRECT) \
    X(WRITE_CONTROL_CALIBRATION, write_control_calibration, 0xCD, "write_control_calibration", PC, CONTROL, CALIBRATION_WRITE, DIRECT) \
    X(REQUEST_CONTROL_CALIBRATION, request_control_calibration, 0xCE, "request_control_calibration", PC, CONTROL, NONE, DIRECT) \
    X(CONTROL_CALIBRATION, control_calibration, 0x39, "control_calibration", CONTROL, PC, CALIBRATION, DIRECT) \
    X(WRITE_SENSOR_CALIBRATION, write_sensor_calibration, 0xD2, "write_sensor_calibration", PC, SENSOR, CALIBRATION_WRITE, DIRECT) \
    X(REQUEST_SENSOR_CALIBRATION, request_sensor_calibration, 0xD3, "request_sensor_calibration", PC, SENSOR, NONE, DIRECT) \
    X(SENSOR_CALIBRATION, sensor_calibration, 0x71, "sensor_calibration", SENSOR, PC, CALIBRATION, DIRECT)

/*
 * Messages as the original 2015 firmware really sent them to the PC.
 * COMM_ERROR_REPORT is the ASCII 'F' 'E' 'L' <header> report; its FROM/TO
 * columns say what the bits of 'F' (0x46) say, not who really sent it.
 */
#define RONNY_MESSAGES_2015(X)                                                     \
    X(ODOMETRY_2015, odometry_2015, 0x41, "odometry", SENSOR, CONTROL, DISTANCE_ONLY, BROADCAST)  \
    X(COMM_ERROR_REPORT, comm_error_report, 0x46, "comm_error_report", SENSOR, CONTROL, BUS_ERROR, DIRECT)

/*
 * Headers the 2015 robot gave a path its bits do not say: X(IDENT, SENDER,
 * RECEIVER). The FROM/TO columns above always say what the bits say (the
 * compile-time check); a row listed here travels from SENDER to RECEIVER
 * instead (ronny_route). 0xD1 reads "PC to sensor", but the control unit
 * sends it to the comm unit's buzzer, and the PC may never send it.
 */
#define RONNY_ROUTE_EXCEPTIONS(X) X(PLAY_SOUND, CONTROL, COMM)

/*
 * The phases of the mission_phase message (0x37): X(IDENT, VALUE, NAME),
 * VALUE the byte on the wire (0, 1, 2, ... in this order), NAME the JSON
 * and log name. The main phases follow the 2015 mission's states in their
 * order (2015 system section 4.1); the Navigate between them is reported
 * as the phase it serves, except the drive from the package to the goal,
 * which is a phase of its own. The three ABORTED_ phases say why a running
 * mission stopped; MANUAL is the switch in manual (the mission, if one
 * ran, was aborted first).
 */
#define RONNY_MISSION_PHASES(X)                                                           \
    X(IDLE, 0, "idle")                       /* autonomous, waiting for the start button */ \
    X(ENTER_MAZE, 1, "enter_maze")           /* start area -> start square */            \
    X(SEARCH, 2, "search")                   /* mapping until the goal's tape */         \
    X(RETURN, 3, "return")                   /* goal -> start square */                  \
    X(GRAB_PACKAGE, 4, "grab_package")       /* into the start area and back */          \
    X(NAVIGATE_TO_GOAL, 5, "navigate_to_goal") /* the shortest known path */              \
    X(DROP_PACKAGE, 6, "drop_package")       /* reverse, open the claw, reverse */       \
    X(END, 7, "end")                         /* -> the start area */                     \
    X(DONE, 8, "done")                       /* stopped in the start area */             \
    X(ABORTED_MANUAL_SWITCH, 9, "aborted_manual_switch")                                 \
    X(ABORTED_COLLISION, 10, "aborted_collision") /* stalled against a wall ahead */      \
    X(ABORTED_STALL, 11, "aborted_stall")    /* wheels driven but not turning */         \
    X(MANUAL, 12, "manual")                  /* the switch says manual */

/*
 * The calibration block's state in a read-back (control_calibration 0x39,
 * sensor_calibration 0x71): X(IDENT, VALUE, NAME), VALUE the status byte
 * (0, 1, 2, ... in this order). With BLANK, DAMAGED and UNKNOWN_VERSION the
 * unit runs on its defaults (the compile-time values of the firmware) and
 * the value is the default in use; after a write the status says what the
 * unit read back from its EEPROM.
 */
#define RONNY_CALIBRATION_STATUSES(X)                                                     \
    X(OK, 0, "ok")                       /* a valid block of this version, in use */    \
    X(BLANK, 1, "blank")                 /* erased EEPROM (all 0xFF): defaults */       \
    X(DAMAGED, 2, "damaged")             /* wrong CRC or field count: defaults */      \
    X(UNKNOWN_VERSION, 3, "unknown_version") /* another layout version: defaults */     \
    X(REJECTED, 4, "rejected")           /* unknown field or value out of range: */     \
                                         /* nothing written, the value in use */        \
    X(WRITE_FAILED, 5, "write_failed")   /* the EEPROM read back other bytes */

/*
 * The fields of each unit's calibration block: X(IDENT, ID, NAME, DEFAULT
 * meaning), ID the field byte of the messages (1, 2, ... in this order; 0
 * is the block itself: its read-back carries the number of fields, and a
 * write of field 0 with value 0 writes the whole block with the defaults).
 * The defaults and the accepted ranges are the firmware's
 * (firmware/core/control/control_calibration.c,
 * firmware/core/sensor/sensor_calibration.c; docs/firmware.md).
 */
#define RONNY_CALIBRATION_BLOCK_FIELD 0u

/* Control unit (0xCD, 0xCE, 0x39). */
#define RONNY_CONTROL_CALIBRATION_FIELDS(X)                                                       \
    X(ROTATION_UNITS_PER_DEGREE, 1, "rotation_units_per_degree") /* 0x41 units per true deg, 1/256 */ \
    X(BRAKE_MM_PER_100_PWM, 2, "brake_mm_per_100_pwm")   /* braking distance per 100 PWM, mm */ \
    X(BRAKE_LEAD_MM, 3, "brake_lead_mm")                 /* added to it, mm */                   \
    X(ROTATE_BRAKE_DEG_PER_100_PWM, 4, "rotate_brake_deg_per_100_pwm") /* turn coast, deg */   \
    X(ARC_LAG_MM, 5, "arc_lag_mm")                       /* the wheels' lag on an arc, mm */     \
    X(MOTOR_TRIM, 6, "motor_trim")                       /* power-on trim, + speeds up left */   \
    X(START_PRESSED_LEVEL, 7, "start_pressed_level")     /* PD0 level of a press: 0 or 1 */

/* Sensor unit (0xD2, 0xD3, 0x71). IR offset: ADC counts added to the
 * reading before the curve; IR scale: the reading's factor in 1/1024,
 * applied first. */
#define RONNY_SENSOR_CALIBRATION_FIELDS(X)                                                      \
    X(DISTANCE_PER_TICK, 1, "distance_per_tick")         /* centre travel per tick, 1/256 mm */ \
    X(RIGHT_FRONT_ON_ADC3, 2, "right_front_on_adc3")     /* 0: ADC2 right front, 1: reverse */ \
    X(ENCODERS_CROSSED, 3, "encoders_crossed")           /* 1: WHEEL_ENC_L on the right wheel */\
    X(TAPE_THRESHOLD, 4, "tape_threshold")               /* floor->5 V share, 1/256 */           \
    X(IR_LEFT_REAR_OFFSET, 5, "ir_left_rear_offset")                                            \
    X(IR_LEFT_REAR_SCALE, 6, "ir_left_rear_scale")                                              \
    X(IR_LEFT_FRONT_OFFSET, 7, "ir_left_front_offset")                                          \
    X(IR_LEFT_FRONT_SCALE, 8, "ir_left_front_scale")                                            \
    X(IR_RIGHT_FRONT_OFFSET, 9, "ir_right_front_offset")                                       \
    X(IR_RIGHT_FRONT_SCALE, 10, "ir_right_front_scale")                                         \
    X(IR_RIGHT_REAR_OFFSET, 11, "ir_right_rear_offset")                                         \
    X(IR_RIGHT_REAR_SCALE, 12, "ir_right_rear_scale")                                           \
    X(IR_FRONT_OFFSET, 13, "ir_front_offset")                                                   \
    X(IR_FRONT_SCALE, 14, "ir_front_scale")                                                     \
    X(ROTATION_PER_TICK, 15, "rotation_per_tick")         /* body turn per tick of a wheel, 1/256 deg */

/* Every entry, each once: for ids, names and pack functions. */
#define RONNY_MESSAGES_ALL(X)  \
    RONNY_MESSAGES_COMMON(X)   \
    RONNY_MESSAGES_STANDARD(X) \
    RONNY_MESSAGES_2015(X)

#endif /* RONNY_MESSAGE_TABLE_H */
