#include "core/bus/bus_queue.h"

#include <string.h>

void bus_queue_init(bus_queue *queue)
{
    memset(queue, 0, sizeof *queue);
}

static uint8_t slot_after(uint8_t index, uint8_t steps)
{
    return (uint8_t)((index + steps) % BUS_QUEUE_CAPACITY);
}

int bus_queue_push(bus_queue *queue, uint8_t address, const uint8_t *frame, uint8_t length)
{
    bus_frame *slot;
    if (queue->count >= BUS_QUEUE_CAPACITY || frame == 0 || length == 0 ||
        length > BUS_FRAME_MAX) {
        if (queue->rejected < UINT16_MAX) {
            queue->rejected++;
        }
        return 0;
    }
    slot = &queue->slots[slot_after(queue->head, queue->count)];
    slot->address = address;
    slot->length = length;
    memcpy(slot->data, frame, length);
    queue->count++;
    return 1;
}

const bus_frame *bus_queue_peek(const bus_queue *queue)
{
    return queue->count == 0 ? 0 : &queue->slots[queue->head];
}

int bus_queue_pop(bus_queue *queue, bus_frame *out)
{
    if (queue->count == 0) {
        return 0;
    }
    if (out != 0) {
        *out = queue->slots[queue->head];
    }
    queue->head = slot_after(queue->head, 1);
    queue->count--;
    return 1;
}

uint8_t bus_queue_count(const bus_queue *queue)
{
    return queue->count;
}

int bus_queue_is_full(const bus_queue *queue)
{
    return queue->count >= BUS_QUEUE_CAPACITY;
}

uint16_t bus_queue_rejected(const bus_queue *queue)
{
    return queue->rejected;
}
