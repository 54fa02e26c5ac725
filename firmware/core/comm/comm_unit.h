/*
 * The communication unit's behaviour, free of hardware: the link between
 * the bus and the PC (Bluetooth serial, 115200 8N1).
 *
 * PC -> robot: the PC's frames (pc_frame_reader.h) go on the bus to their
 * receiver (bus_address_for_header): drive commands and KP/KD/trim to the
 * control unit, tape calibration to the sensor unit. Other bytes are
 * dropped and counted.
 * Robot -> PC: every bus message for the PC as it is (control unit map and
 * mode messages, regulator settings, 0x70 tape reference), 0x42 tape found
 * as it is, 0x40 as 0xB0 at 5 Hz and 0x41 summed at 5 Hz (relay.h), and
 * once a second the unit's own bus health (0xB1). Everything else from the
 * bus is ignored and counted.
 *
 * The control unit's play_sound (0xD1) drives the buzzer (sound_player.h);
 * it is never taken from the PC.
 *
 * Inputs are step functions called by the chip (firmware/avr/comm) or the
 * simulator; time comes in as now_ms.
 */
#ifndef RONNY_COMM_UNIT_H
#define RONNY_COMM_UNIT_H

#include <stdint.h>

#include "core/bus/bus_frame.h"
#include "core/comm/pc_frame_reader.h"
#include "core/comm/relay.h"
#include "core/comm/sound_player.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The bus health report's period (0xB1). */
#define COMM_BUS_HEALTH_PERIOD_MS 1000u

/* What the hardware counts on the unit's bus and UART since power-on. */
typedef struct {
    uint32_t arbitration_lost; /* bus tries lost to another master */
    uint32_t retries;          /* bus tries repeated after a loss or NACK */
    uint32_t frames_lost;      /* given up after the last try, refused by a full
                                  transmit queue, or received into a full ring */
    uint32_t uart_bytes_lost;  /* from the PC: hardware overrun or full ring */
} comm_link_counters;

/* What the unit drives. uart_write takes a whole frame for the PC: it
 * returns 1 when all length bytes were queued for sending, 0 when none were
 * (no room); it never queues part of a frame. set_tone sounds the buzzer at
 * a frequency in Hz (0: silent). read_link_counters fills the hardware's
 * counters for the bus health report. Any of them may be NULL. */
typedef struct {
    void *context;
    bus_send_fn bus_send;
    int (*uart_write)(void *context, const uint8_t *bytes, uint8_t length);
    void (*set_tone)(void *context, uint16_t hz);
    void (*read_link_counters)(void *context, comm_link_counters *counters);
} comm_unit_outputs;

typedef struct {
    uint32_t to_bus;         /* PC frames handed to the bus */
    uint32_t to_pc;          /* frames handed to the UART */
    uint32_t bus_ignored;    /* bus frames not relayed (unknown, not for the PC, bad length) */
    uint32_t bus_send_failures;  /* PC frames the bus driver refused */
    uint32_t uart_overflows;     /* frames for the PC the UART could not take */
    uint32_t sounds;             /* play_sound commands obeyed */
} comm_unit_counters;

typedef struct {
    comm_unit_outputs out;
    pc_frame_reader reader;
    sensor_decimator sensors;
    odometry_summer odometry;
    sound_player sound;
    uint16_t tone_hz;        /* what the buzzer sounds now */
    uint32_t next_health_ms; /* when the next 0xB1 is due */
    comm_unit_counters counters;
} comm_unit;

/* Starts the unit at now_ms. outputs is copied. */
void comm_unit_init(comm_unit *unit, const comm_unit_outputs *outputs, uint32_t now_ms);

/* One byte from the PC. */
void comm_unit_uart_byte(comm_unit *unit, uint8_t byte, uint32_t now_ms);

/* A complete frame arrived on the bus (frame[0] is the header). */
void comm_unit_bus_frame(comm_unit *unit, const uint8_t *frame, uint8_t length, uint32_t now_ms);

/* Call often (every main-loop pass, or at least every 10 ms): relays summed
 * odometry when due, abandons a stalled PC frame and sends the bus health
 * once a second. */
void comm_unit_tick(comm_unit *unit, uint32_t now_ms);

/* Note ticks of the buzzer's clock since the last call (sound_player.h). */
void comm_unit_note_ticks(comm_unit *unit, uint16_t ticks);

/* Bytes from the PC that were dropped: no PC header, or part of a frame
 * that timed out or was invalid. */
uint32_t comm_unit_pc_bytes_dropped(const comm_unit *unit);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_COMM_UNIT_H */
