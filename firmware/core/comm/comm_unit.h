/*
 * The communication unit's behaviour, free of hardware: the link between
 * the bus and the PC (Bluetooth serial, 115200 8N1).
 *
 * PC -> robot: the PC's frames (pc_frame_reader.h) go on the bus to their
 * receiver (bus_address_for_header): drive commands and KP/KD/trim to the
 * control unit, tape calibration to the sensor unit. Other bytes are
 * dropped and counted.
 * Robot -> PC: every bus message for the PC as it is (control unit map and
 * mode messages, 0x70 tape reference), 0x42 tape found as it is, 0x40 as
 * 0xB0 at 5 Hz and 0x41 summed at 5 Hz (relay.h). Everything else from the
 * bus is ignored and counted.
 *
 * Inputs are step functions called by the chip (firmware/avr/comm) or the
 * simulator; time comes in as now_ms.
 */
#ifndef RONNY_COMM_UNIT_H
#define RONNY_COMM_UNIT_H

#include <stdint.h>

#include "bus_frame.h"
#include "pc_frame_reader.h"
#include "relay.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the unit drives. uart_write takes a whole frame for the PC: it
 * returns 1 when all length bytes were queued for sending, 0 when none were
 * (no room); it never queues part of a frame. */
typedef struct {
    void *context;
    bus_send_fn bus_send;
    int (*uart_write)(void *context, const uint8_t *bytes, uint8_t length);
} comm_unit_outputs;

typedef struct {
    uint32_t to_bus;         /* PC frames handed to the bus */
    uint32_t to_pc;          /* frames handed to the UART */
    uint32_t bus_ignored;    /* bus frames not relayed (unknown, not for the PC, bad length) */
    uint32_t bus_send_failures;  /* PC frames the bus driver refused */
    uint32_t uart_overflows;     /* frames for the PC the UART could not take */
} comm_unit_counters;

typedef struct {
    comm_unit_outputs out;
    pc_frame_reader reader;
    sensor_decimator sensors;
    odometry_summer odometry;
    comm_unit_counters counters;
} comm_unit;

/* Starts the unit at now_ms. outputs is copied. */
void comm_unit_init(comm_unit *unit, const comm_unit_outputs *outputs, uint32_t now_ms);

/* One byte from the PC. */
void comm_unit_uart_byte(comm_unit *unit, uint8_t byte, uint32_t now_ms);

/* A complete frame arrived on the bus (frame[0] is the header). */
void comm_unit_bus_frame(comm_unit *unit, const uint8_t *frame, uint8_t length, uint32_t now_ms);

/* Call often (every main-loop pass, or at least every 10 ms): relays summed
 * odometry when due and abandons a stalled PC frame. */
void comm_unit_tick(comm_unit *unit, uint32_t now_ms);

/* Bytes from the PC that were dropped: no PC header, or part of a frame
 * that timed out or was invalid. */
uint32_t comm_unit_pc_bytes_dropped(const comm_unit *unit);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_COMM_UNIT_H */
