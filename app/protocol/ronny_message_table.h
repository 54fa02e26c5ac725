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
    X(MISSION_PHASE, 3) /* phase (RONNY_MISSION_PHASES), x, y: its square */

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
 * and the PC's request for it (the 2015 PC could only guess the phase), and
 * the control unit's report of IR readings it could not use (BYTE: bit i
 * for sensor i in 0x40 order; firmware/core/control/control_readings.h).
 */
#define RONNY_MESSAGES_STANDARD(X)                                                                   \
    X(ODOMETRY, odometry, 0x41, "odometry", SENSOR, CONTROL, ODOMETRY, BROADCAST)                    \
    X(REGULATOR_SETTINGS, regulator_settings, 0x36, "regulator_settings", CONTROL, PC, REGULATOR, DIRECT) \
    X(BUS_HEALTH, bus_health, 0xB1, "bus_health", COMM, PC, BUS_HEALTH, DIRECT)                      \
    X(REQUEST_REGULATOR_SETTINGS, request_regulator_settings, 0xCA, "request_regulator_settings", PC, CONTROL, NONE, DIRECT) \
    X(STOP, stop, 0xCB, "stop", PC, CONTROL, NONE, DIRECT)                                           \
    X(MISSION_PHASE, mission_phase, 0x37, "mission_phase", CONTROL, PC, MISSION_PHASE, DIRECT)       \
    X(REQUEST_MISSION_PHASE, request_mission_phase, 0xCC, "request_mission_phase", PC, CONTROL, NONE, DIRECT) \
    X(IMPLAUSIBLE_READINGS, implausible_readings, 0x38, "implausible_readings", CONTROL, PC, BYTE, DIRECT)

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

/* Every entry, each once: for ids, names and pack functions. */
#define RONNY_MESSAGES_ALL(X)  \
    RONNY_MESSAGES_COMMON(X)   \
    RONNY_MESSAGES_STANDARD(X) \
    RONNY_MESSAGES_2015(X)

#endif /* RONNY_MESSAGE_TABLE_H */
