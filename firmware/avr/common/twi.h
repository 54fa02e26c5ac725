/*
 * Interrupt-driven multi-master I2C (TWI) for the three units.
 *
 * Every unit is both master (it sends its own messages, master writes only)
 * and slave (its own address and the general call are acknowledged). The
 * queues and the retry rule are the portable bus layer
 * (firmware/core/bus/bus_transmit.h, bus_queue.h):
 * - twi_send never waits and never drops a message because the bus or the
 *   unit is busy: the whole frame goes into the transmit ring and the
 *   interrupt sends the ring in order.
 * - A frame that loses arbitration or is not acknowledged is tried again,
 *   up to BUS_TRANSMIT_MAX_ATTEMPTS times, then dropped and counted.
 * - Received frames (complete at the STOP condition) go into a receive
 *   ring; twi_receive takes them out in the main loop.
 */
#ifndef RONNY_AVR_TWI_H
#define RONNY_AVR_TWI_H

#include <stdint.h>

#include "core/bus/bus_frame.h"
#include "core/bus/bus_transmit.h"

/* The bus speed of the 2015 board ("about 400 kbit/s" in the 2015
 * documentation, 2015 system section 2.4): asked
 * for 360 kHz, twi_init's rounding gives the 2015 bit-rate registers exactly,
 * TWBR 20 at 20 MHz (357 kHz) and 18 at 18.432 MHz (354 kHz), the speeds
 * the board's 1 kOhm pull-ups were proven with. */
#define TWI_SCL_HZ 360000ul

typedef struct {
    bus_transmit_counters transmit; /* sent, arbitration lost, nacked, dropped */
    uint16_t transmit_rejected;     /* twi_send calls refused: ring full */
    uint16_t receive_rejected;      /* received frames lost: ring full */
    uint16_t receive_too_long;      /* received frames longer than BUS_FRAME_MAX */
    uint16_t bus_errors;            /* illegal START/STOP seen on the bus */
} twi_counters;

/* Enables the TWI as slave on own_address (7-bit, BUS_ADDRESS_*) with the
 * general call, clocked at scl_hz or just below. Interrupts must be enabled
 * (sei) for anything to move. */
void twi_init(uint8_t own_address, uint32_t f_cpu, uint32_t scl_hz);

/* Queues one frame for address. Returns 1 when queued, 0 when the transmit
 * ring is full or the length is 0 or above BUS_FRAME_MAX. Callable from the
 * main loop and from interrupts. Matches bus_send_fn (context unused). */
int twi_send(void *context, uint8_t address, const uint8_t *frame, uint8_t length);

/* Takes the oldest received frame. Returns 0 when there is none. */
int twi_receive(bus_frame *out);

/* A snapshot of the counters. */
void twi_get_counters(twi_counters *out);

#endif /* RONNY_AVR_TWI_H */
