/*
 * A ring buffer of whole bus frames, first in first out.
 *
 * The TWI driver keeps one for sending (a unit can queue several messages
 * while the bus or its own transmitter is busy; the 2015 robot lost them
 * there) and one for receiving (a new message can arrive before the last one
 * is handled). The simulator uses the same queues for its bus model.
 *
 * Not thread safe: on the chip the caller wraps calls from the main loop in
 * an atomic block, because the TWI interrupt uses the same queue.
 */
#ifndef RONNY_BUS_QUEUE_H
#define RONNY_BUS_QUEUE_H

#include <stdint.h>

#include "core/bus/bus_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Frames a queue holds. 8 x 13 bytes: the burst of a map update plus
 * sensor messages fits, and the RAM cost stays small. */
#define BUS_QUEUE_CAPACITY 8u

typedef struct {
    bus_frame slots[BUS_QUEUE_CAPACITY];
    uint8_t head;      /* index of the oldest frame */
    uint8_t count;     /* frames held */
    uint16_t rejected; /* frames refused because the queue was full or bad */
} bus_queue;

void bus_queue_init(bus_queue *queue);

/* Appends a copy of a frame. Returns 1 on success; 0 when the queue is full
 * or length is 0 or above BUS_FRAME_MAX, which counts one rejection and
 * leaves the queue as it was. */
int bus_queue_push(bus_queue *queue, uint8_t address, const uint8_t *frame, uint8_t length);

/* The oldest frame, or NULL when empty. Valid until the next pop. */
const bus_frame *bus_queue_peek(const bus_queue *queue);

/* Removes the oldest frame, copying it to *out when out is not NULL.
 * Returns 0 when the queue is empty. */
int bus_queue_pop(bus_queue *queue, bus_frame *out);

uint8_t bus_queue_count(const bus_queue *queue);
int bus_queue_is_full(const bus_queue *queue);
uint16_t bus_queue_rejected(const bus_queue *queue);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_BUS_QUEUE_H */
