/*
 * The sending side of a unit's bus driver, without the hardware: a transmit
 * queue plus the retry rule. The TWI interrupt (or the simulated bus) asks
 * for the frame to send next, tries it, and reports the outcome; a frame
 * that lost arbitration or was not acknowledged is tried again up to
 * BUS_TRANSMIT_MAX_ATTEMPTS times in all, then dropped and counted.
 *
 *   bus_transmit_enqueue(tx, address, frame, len)   main loop (atomic on AVR)
 *   f = bus_transmit_next(tx)                       bus free: start f
 *   bus_transmit_report(tx, BUS_OUTCOME_SENT)       at STOP / NACK / lost
 */
#ifndef RONNY_BUS_TRANSMIT_H
#define RONNY_BUS_TRANSMIT_H

#include <stdint.h>

#include "core/bus/bus_frame.h"
#include "core/bus/bus_queue.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Tries per frame (the first try included) before it is dropped. */
#define BUS_TRANSMIT_MAX_ATTEMPTS 4u

typedef enum {
    BUS_OUTCOME_SENT = 0,             /* every byte acknowledged, STOP sent */
    BUS_OUTCOME_ARBITRATION_LOST = 1, /* another master won the bus */
    BUS_OUTCOME_NACK = 2              /* address or a data byte not acknowledged */
} bus_outcome;

typedef struct {
    uint32_t sent;             /* frames delivered */
    uint32_t arbitration_lost; /* tries lost to another master */
    uint32_t nacked;           /* tries not acknowledged */
    uint32_t dropped;          /* frames given up after the last try */
    uint32_t retries;          /* failed tries followed by another try */
} bus_transmit_counters;

typedef struct {
    bus_queue queue;
    uint8_t attempts; /* tries already made with the oldest frame */
    bus_transmit_counters counters;
} bus_transmit;

void bus_transmit_init(bus_transmit *tx);

/* Queues a frame. Returns 0 (and the queue counts a rejection) when full. */
int bus_transmit_enqueue(bus_transmit *tx, uint8_t address, const uint8_t *frame,
                         uint8_t length);

/* The frame to send next (the oldest), or NULL when nothing is waiting. */
const bus_frame *bus_transmit_next(const bus_transmit *tx);

/* The outcome of one try with the frame bus_transmit_next returned.
 * Returns 1 when that frame is finished (sent or dropped), 0 when it stays
 * at the front to be tried again. Ignored (returns 0) when the queue is
 * empty. */
int bus_transmit_report(bus_transmit *tx, bus_outcome outcome);

uint8_t bus_transmit_pending(const bus_transmit *tx);

/* Frames the queue refused because it was full. */
uint16_t bus_transmit_rejected(const bus_transmit *tx);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_BUS_TRANSMIT_H */
