/*
 * Golden vectors from the 2015 message table (2015 system section 2.2) and
 * the 2015 behaviour (section 2.3). Bytes are written out by hand on purpose;
 * see golden_vectors.h.
 *
 * Conventions checked here: 16-bit distances high byte first; odometry and
 * motor trim are two's-complement signed bytes; map coordinates 0..32;
 * KP/KD travel as one byte in units of 32 (100 = 3200, 145 = 4640).
 */
#include "tests/protocol/golden_vectors.h"

#define COORD(ident, xv, yv) {.id = RONNY_MSG_##ident, .u.coordinates = {.x = (xv), .y = (yv)}}
#define BARE(ident) {.id = RONNY_MSG_##ident}

const golden_vector golden_vectors[] = {
    /* ---- control -> PC ---- */
    {RONNY_MSG_POSITION, GOLDEN_IN_BOTH, 3, {0x30, 0x03, 0x1D}, COORD(POSITION, 3, 29),
     "{\"offset\":0,\"header\":\"0x30\",\"type\":\"position\",\"from\":\"control\",\"to\":\"pc\","
     "\"x\":3,\"y\":29}"},
    {RONNY_MSG_POSITION, GOLDEN_IN_BOTH, 3, {0x30, 0x20, 0x20}, COORD(POSITION, 32, 32),
     "{\"offset\":0,\"header\":\"0x30\",\"type\":\"position\",\"from\":\"control\",\"to\":\"pc\","
     "\"x\":32,\"y\":32}"},
    {RONNY_MSG_AUTONOMOUS_MODE, GOLDEN_IN_BOTH, 1, {0x31}, BARE(AUTONOMOUS_MODE),
     "{\"offset\":0,\"header\":\"0x31\",\"type\":\"autonomous_mode\",\"from\":\"control\",\"to\":\"pc\"}"},
    {RONNY_MSG_MANUAL_MODE, GOLDEN_IN_BOTH, 1, {0x32}, BARE(MANUAL_MODE),
     "{\"offset\":0,\"header\":\"0x32\",\"type\":\"manual_mode\",\"from\":\"control\",\"to\":\"pc\"}"},
    {RONNY_MSG_MAPPED_SQUARE, GOLDEN_IN_BOTH, 3, {0x33, 0x00, 0x20}, COORD(MAPPED_SQUARE, 0, 32),
     "{\"offset\":0,\"header\":\"0x33\",\"type\":\"mapped_square\",\"from\":\"control\",\"to\":\"pc\","
     "\"x\":0,\"y\":32}"},
    {RONNY_MSG_MAPPED_WALL, GOLDEN_IN_BOTH, 3, {0x34, 0x20, 0x00}, COORD(MAPPED_WALL, 32, 0),
     "{\"offset\":0,\"header\":\"0x34\",\"type\":\"mapped_wall\",\"from\":\"control\",\"to\":\"pc\","
     "\"x\":32,\"y\":0}"},
    {RONNY_MSG_MAPPED_GOAL, GOLDEN_IN_BOTH, 3, {0x35, 0x11, 0x05}, COORD(MAPPED_GOAL, 17, 5),
     "{\"offset\":0,\"header\":\"0x35\",\"type\":\"mapped_goal\",\"from\":\"control\",\"to\":\"pc\","
     "\"x\":17,\"y\":5}"},
    /* Added to the 2015 table: KP byte 100 (3200), KD byte 145 (4640), trim -5. */
    {RONNY_MSG_REGULATOR_SETTINGS, GOLDEN_IN_STANDARD, 4, {0x36, 0x64, 0x91, 0xFB},
     {.id = RONNY_MSG_REGULATOR_SETTINGS, .u.regulator = {.kp_byte = 100, .kd_byte = 145, .trim = -5}},
     "{\"offset\":0,\"header\":\"0x36\",\"type\":\"regulator_settings\",\"from\":\"control\",\"to\":\"pc\","
     "\"kp\":100,\"kd\":145,\"trim\":-5}"},
    {RONNY_MSG_REGULATOR_SETTINGS, GOLDEN_IN_STANDARD, 4, {0x36, 0xFF, 0x00, 0x7F},
     {.id = RONNY_MSG_REGULATOR_SETTINGS, .u.regulator = {.kp_byte = 255, .kd_byte = 0, .trim = 127}},
     "{\"offset\":0,\"header\":\"0x36\",\"type\":\"regulator_settings\",\"from\":\"control\",\"to\":\"pc\","
     "\"kp\":255,\"kd\":0,\"trim\":127}"},
    /* Added to the 2015 table: the mission phase, search (2) in square (15, 16), and
     * aborted after a collision (10) in square (3, 29). */
    {RONNY_MSG_MISSION_PHASE, GOLDEN_IN_STANDARD, 4, {0x37, 0x02, 0x0F, 0x10},
     {.id = RONNY_MSG_MISSION_PHASE, .u.mission_phase = {.phase = 2, .x = 15, .y = 16}},
     "{\"offset\":0,\"header\":\"0x37\",\"type\":\"mission_phase\",\"from\":\"control\",\"to\":\"pc\","
     "\"phase\":\"search\",\"x\":15,\"y\":16}"},
    {RONNY_MSG_MISSION_PHASE, GOLDEN_IN_STANDARD, 4, {0x37, 0x0A, 0x03, 0x1D},
     {.id = RONNY_MSG_MISSION_PHASE, .u.mission_phase = {.phase = 10, .x = 3, .y = 29}},
     "{\"offset\":0,\"header\":\"0x37\",\"type\":\"mission_phase\",\"from\":\"control\",\"to\":\"pc\","
     "\"phase\":\"aborted_collision\",\"x\":3,\"y\":29}"},
    /* Added to the 2015 table: IR readings the control unit did not use,
     * left rear, left front and front (bits 0, 1, 4). */
    {RONNY_MSG_IMPLAUSIBLE_READINGS, GOLDEN_IN_STANDARD, 2, {0x38, 0x13},
     {.id = RONNY_MSG_IMPLAUSIBLE_READINGS, .u.value = 19},
     "{\"offset\":0,\"header\":\"0x38\",\"type\":\"implausible_readings\",\"from\":\"control\",\"to\":\"pc\","
     "\"value\":19}"},

    /* ---- sensor -> others ---- */
    /* left rear 140, left front 291, right front above range, right rear
     * below range, front 891: big-endian pairs. */
    {RONNY_MSG_SENSOR_READINGS, GOLDEN_IN_BOTH, 11,
     {0x40, 0x00, 0x8C, 0x01, 0x23, 0xFF, 0xFF, 0x00, 0x00, 0x03, 0x7B},
     {.id = RONNY_MSG_SENSOR_READINGS, .u.distances_mm = {140, 291, 65535, 0, 891}},
     "{\"offset\":0,\"header\":\"0x40\",\"type\":\"sensor_readings\",\"from\":\"sensor\",\"to\":\"control\","
     "\"left_rear\":140,\"left_front\":291,\"right_front\":65535,\"right_rear\":0,\"front\":891}"},
    /* Standard 0x41: distance -3 mm (0xFD), rotation +20 degrees (0x14). */
    {RONNY_MSG_ODOMETRY, GOLDEN_IN_STANDARD, 3, {0x41, 0xFD, 0x14},
     {.id = RONNY_MSG_ODOMETRY, .u.odometry = {.distance_mm = -3, .rotation_deg = 20}},
     "{\"offset\":0,\"header\":\"0x41\",\"type\":\"odometry\",\"from\":\"sensor\",\"to\":\"control\","
     "\"distance_mm\":-3,\"rotation_deg\":20}"},
    /* The extremes of a signed byte. */
    {RONNY_MSG_ODOMETRY, GOLDEN_IN_STANDARD, 3, {0x41, 0x7F, 0x80},
     {.id = RONNY_MSG_ODOMETRY, .u.odometry = {.distance_mm = 127, .rotation_deg = -128}},
     "{\"offset\":0,\"header\":\"0x41\",\"type\":\"odometry\",\"from\":\"sensor\",\"to\":\"control\","
     "\"distance_mm\":127,\"rotation_deg\":-128}"},
    {RONNY_MSG_TAPE_FOUND, GOLDEN_IN_BOTH, 1, {0x42}, BARE(TAPE_FOUND),
     "{\"offset\":0,\"header\":\"0x42\",\"type\":\"tape_found\",\"from\":\"sensor\",\"to\":\"control\"}"},
    {RONNY_MSG_TAPE_REFERENCE, GOLDEN_IN_BOTH, 2, {0x70, 0xA7},
     {.id = RONNY_MSG_TAPE_REFERENCE, .u.value = 167},
     "{\"offset\":0,\"header\":\"0x70\",\"type\":\"tape_reference\",\"from\":\"sensor\",\"to\":\"pc\","
     "\"value\":167}"},

    /* ---- comm -> PC ---- */
    {RONNY_MSG_SENSOR_RELAY, GOLDEN_IN_BOTH, 11,
     {0xB0, 0x00, 0x47, 0x01, 0x30, 0x00, 0x94, 0x03, 0xE8, 0x12, 0x34},
     {.id = RONNY_MSG_SENSOR_RELAY, .u.distances_mm = {71, 304, 148, 1000, 4660}},
     "{\"offset\":0,\"header\":\"0xb0\",\"type\":\"sensor_relay\",\"from\":\"comm\",\"to\":\"pc\","
     "\"left_rear\":71,\"left_front\":304,\"right_front\":148,\"right_rear\":1000,\"front\":4660}"},

    /* ---- PC -> control ---- */
    {RONNY_MSG_DRIVE_FORWARD, GOLDEN_IN_BOTH, 1, {0xC1}, BARE(DRIVE_FORWARD),
     "{\"offset\":0,\"header\":\"0xc1\",\"type\":\"drive_forward\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_TURN_RIGHT, GOLDEN_IN_BOTH, 1, {0xC2}, BARE(TURN_RIGHT),
     "{\"offset\":0,\"header\":\"0xc2\",\"type\":\"turn_right\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_TURN_LEFT, GOLDEN_IN_BOTH, 1, {0xC3}, BARE(TURN_LEFT),
     "{\"offset\":0,\"header\":\"0xc3\",\"type\":\"turn_left\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_DRIVE_BACKWARD, GOLDEN_IN_BOTH, 1, {0xC4}, BARE(DRIVE_BACKWARD),
     "{\"offset\":0,\"header\":\"0xc4\",\"type\":\"drive_backward\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_DRIVE_FORWARD_RIGHT, GOLDEN_IN_BOTH, 1, {0xC5}, BARE(DRIVE_FORWARD_RIGHT),
     "{\"offset\":0,\"header\":\"0xc5\",\"type\":\"drive_forward_right\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_DRIVE_FORWARD_LEFT, GOLDEN_IN_BOTH, 1, {0xC6}, BARE(DRIVE_FORWARD_LEFT),
     "{\"offset\":0,\"header\":\"0xc6\",\"type\":\"drive_forward_left\",\"from\":\"pc\",\"to\":\"control\"}"},
    /* KP 3200 travels as 100 (units of 32), KD 4640 as 145. */
    {RONNY_MSG_SET_KP, GOLDEN_IN_BOTH, 2, {0xC7, 0x64}, {.id = RONNY_MSG_SET_KP, .u.value = 100},
     "{\"offset\":0,\"header\":\"0xc7\",\"type\":\"set_kp\",\"from\":\"pc\",\"to\":\"control\","
     "\"value\":100}"},
    {RONNY_MSG_SET_KD, GOLDEN_IN_BOTH, 2, {0xC8, 0x91}, {.id = RONNY_MSG_SET_KD, .u.value = 145},
     "{\"offset\":0,\"header\":\"0xc8\",\"type\":\"set_kd\",\"from\":\"pc\",\"to\":\"control\","
     "\"value\":145}"},
    /* Trim -5 (right motor faster) is 0xFB. */
    {RONNY_MSG_SET_MOTOR_TRIM, GOLDEN_IN_BOTH, 2, {0xC9, 0xFB},
     {.id = RONNY_MSG_SET_MOTOR_TRIM, .u.signed_value = -5},
     "{\"offset\":0,\"header\":\"0xc9\",\"type\":\"set_motor_trim\",\"from\":\"pc\",\"to\":\"control\","
     "\"value\":-5}"},
    {RONNY_MSG_SET_MOTOR_TRIM, GOLDEN_IN_BOTH, 2, {0xC9, 0x05},
     {.id = RONNY_MSG_SET_MOTOR_TRIM, .u.signed_value = 5},
     "{\"offset\":0,\"header\":\"0xc9\",\"type\":\"set_motor_trim\",\"from\":\"pc\",\"to\":\"control\","
     "\"value\":5}"},

    /* ---- PC -> sensor ---- */
    /* Added to the 2015 table: the calibration read-backs. The control unit's
     * motor trim (field 6) is -5, stored in a valid block of version 1; the
     * sensor unit's EEPROM is blank (version byte 0xFF), block (field 0) of
     * 14 fields, defaults in use. */
    {RONNY_MSG_CONTROL_CALIBRATION, GOLDEN_IN_STANDARD, 6, {0x39, 0x00, 0x01, 0x06, 0xFF, 0xFB},
     {.id = RONNY_MSG_CONTROL_CALIBRATION,
      .u.calibration = {.status = 0, .version = 1, .field = 6, .value = -5}},
     "{\"offset\":0,\"header\":\"0x39\",\"type\":\"control_calibration\",\"from\":\"control\",\"to\":\"pc\","
     "\"status\":\"ok\",\"version\":1,\"field\":\"motor_trim\",\"value\":-5}"},
    {RONNY_MSG_SENSOR_CALIBRATION, GOLDEN_IN_STANDARD, 6, {0x71, 0x01, 0xFF, 0x00, 0x00, 0x0E},
     {.id = RONNY_MSG_SENSOR_CALIBRATION,
      .u.calibration = {.status = 1, .version = 255, .field = 0, .value = 14}},
     "{\"offset\":0,\"header\":\"0x71\",\"type\":\"sensor_calibration\",\"from\":\"sensor\",\"to\":\"pc\","
     "\"status\":\"blank\",\"version\":255,\"field\":\"block\",\"value\":14}"},
    /* The writes: 298/256 rotation units per degree (field 1) to the control
     * unit, right front on ADC3 (field 2 = 1) to the sensor unit. */
    {RONNY_MSG_WRITE_CONTROL_CALIBRATION, GOLDEN_IN_STANDARD, 4, {0xCD, 0x01, 0x01, 0x2A},
     {.id = RONNY_MSG_WRITE_CONTROL_CALIBRATION, .u.calibration_write = {.field = 1, .value = 298}},
     "{\"offset\":0,\"header\":\"0xcd\",\"type\":\"write_control_calibration\",\"from\":\"pc\",\"to\":\"control\","
     "\"field\":\"rotation_units_per_degree\",\"value\":298}"},
    {RONNY_MSG_WRITE_SENSOR_CALIBRATION, GOLDEN_IN_STANDARD, 4, {0xD2, 0x02, 0x00, 0x01},
     {.id = RONNY_MSG_WRITE_SENSOR_CALIBRATION, .u.calibration_write = {.field = 2, .value = 1}},
     "{\"offset\":0,\"header\":\"0xd2\",\"type\":\"write_sensor_calibration\",\"from\":\"pc\",\"to\":\"sensor\","
     "\"field\":\"right_front_on_adc3\",\"value\":1}"},
    {RONNY_MSG_REQUEST_CONTROL_CALIBRATION, GOLDEN_IN_STANDARD, 1, {0xCE}, BARE(REQUEST_CONTROL_CALIBRATION),
     "{\"offset\":0,\"header\":\"0xce\",\"type\":\"request_control_calibration\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_REQUEST_SENSOR_CALIBRATION, GOLDEN_IN_STANDARD, 1, {0xD3}, BARE(REQUEST_SENSOR_CALIBRATION),
     "{\"offset\":0,\"header\":\"0xd3\",\"type\":\"request_sensor_calibration\",\"from\":\"pc\",\"to\":\"sensor\"}"},
    {RONNY_MSG_CALIBRATE_TAPE_SENSOR, GOLDEN_IN_BOTH, 1, {0xD0}, BARE(CALIBRATE_TAPE_SENSOR),
     "{\"offset\":0,\"header\":\"0xd0\",\"type\":\"calibrate_tape_sensor\",\"from\":\"pc\",\"to\":\"sensor\"}"},
    {RONNY_MSG_REQUEST_REGULATOR_SETTINGS, GOLDEN_IN_STANDARD, 1, {0xCA}, BARE(REQUEST_REGULATOR_SETTINGS),
     "{\"offset\":0,\"header\":\"0xca\",\"type\":\"request_regulator_settings\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_STOP, GOLDEN_IN_STANDARD, 1, {0xCB}, BARE(STOP),
     "{\"offset\":0,\"header\":\"0xcb\",\"type\":\"stop\",\"from\":\"pc\",\"to\":\"control\"}"},
    {RONNY_MSG_REQUEST_MISSION_PHASE, GOLDEN_IN_STANDARD, 1, {0xCC}, BARE(REQUEST_MISSION_PHASE),
     "{\"offset\":0,\"header\":\"0xcc\",\"type\":\"request_mission_phase\",\"from\":\"pc\",\"to\":\"control\"}"},

    /* ---- control -> comm (the bits say PC -> sensor: a 2015 header) ---- */
    /* Tune 1 (the siren) and 11 (stop). */
    {RONNY_MSG_PLAY_SOUND, GOLDEN_IN_BOTH, 2, {0xD1, 0x01}, {.id = RONNY_MSG_PLAY_SOUND, .u.value = 1},
     "{\"offset\":0,\"header\":\"0xd1\",\"type\":\"play_sound\",\"from\":\"pc\",\"to\":\"sensor\","
     "\"value\":1}"},
    {RONNY_MSG_PLAY_SOUND, GOLDEN_IN_BOTH, 2, {0xD1, 0x0B}, {.id = RONNY_MSG_PLAY_SOUND, .u.value = 11},
     "{\"offset\":0,\"header\":\"0xd1\",\"type\":\"play_sound\",\"from\":\"pc\",\"to\":\"sensor\","
     "\"value\":11}"},

    /* ---- comm -> PC, added to the 2015 table: bus counters, big-endian ---- */
    {RONNY_MSG_BUS_HEALTH, GOLDEN_IN_STANDARD, 9, {0xB1, 0x00, 0x03, 0x01, 0x02, 0x00, 0x00, 0xFF, 0xFF},
     {.id = RONNY_MSG_BUS_HEALTH,
      .u.bus_health = {.arbitration_lost = 3, .retries = 258, .dropped_frames = 0, .uart_overruns = 65535}},
     "{\"offset\":0,\"header\":\"0xb1\",\"type\":\"bus_health\",\"from\":\"comm\",\"to\":\"pc\","
     "\"arbitration_lost\":3,\"retries\":258,\"dropped_frames\":0,\"uart_overruns\":65535}"},

    /* ---- what the 2015 communication unit really sent ---- */
    /* 0x41 with one data byte: the accumulated distance, no rotation. */
    {RONNY_MSG_ODOMETRY_2015, GOLDEN_IN_2015, 2, {0x41, 0x64},
     {.id = RONNY_MSG_ODOMETRY_2015, .u.odometry = {.distance_mm = 100, .rotation_deg = 0}},
     "{\"offset\":0,\"header\":\"0x41\",\"type\":\"odometry\",\"from\":\"sensor\",\"to\":\"control\","
     "\"distance_mm\":100}"},
    {RONNY_MSG_ODOMETRY_2015, GOLDEN_IN_2015, 2, {0x41, 0xF6},
     {.id = RONNY_MSG_ODOMETRY_2015, .u.odometry = {.distance_mm = -10, .rotation_deg = 0}},
     "{\"offset\":0,\"header\":\"0x41\",\"type\":\"odometry\",\"from\":\"sensor\",\"to\":\"control\","
     "\"distance_mm\":-10}"},
    /* 'F' 'E' 'L' and the bus header the communication unit did not know. */
    {RONNY_MSG_COMM_ERROR_REPORT, GOLDEN_IN_2015, 4, {0x46, 0x45, 0x4C, 0xD1},
     {.id = RONNY_MSG_COMM_ERROR_REPORT, .u.bus_header = 0xD1},
     "{\"offset\":0,\"header\":\"0x46\",\"type\":\"comm_error_report\",\"from\":\"sensor\",\"to\":\"control\","
     "\"bus_header\":\"0xd1\"}"},
};

const size_t golden_vector_count = sizeof golden_vectors / sizeof golden_vectors[0];
