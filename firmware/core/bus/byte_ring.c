#include "core/bus/byte_ring.h"

int byte_ring_init(byte_ring *ring, volatile uint8_t *storage, uint8_t size)
{
    ring->head = 0;
    ring->tail = 0;
    ring->overflows = 0;
    if (storage == 0 || size < 2) {
        ring->data = 0;
        ring->size = 0;
        return 0;
    }
    ring->data = storage;
    ring->size = size;
    return 1;
}

static uint8_t next_index(const byte_ring *ring, uint8_t index)
{
    return (uint8_t)(index + 1u == ring->size ? 0u : index + 1u);
}

static void count_overflow(byte_ring *ring)
{
    if (ring->overflows < UINT16_MAX) {
        ring->overflows++;
    }
}

int byte_ring_put(byte_ring *ring, uint8_t byte)
{
    uint8_t head = ring->head;
    if (ring->size == 0 || next_index(ring, head) == ring->tail) {
        count_overflow(ring);
        return 0;
    }
    ring->data[head] = byte;
    ring->head = next_index(ring, head); /* publish after the data */
    return 1;
}

int byte_ring_put_all(byte_ring *ring, const uint8_t *bytes, uint8_t length)
{
    uint8_t i;
    if (byte_ring_free(ring) < length || (bytes == 0 && length > 0)) {
        count_overflow(ring);
        return 0;
    }
    for (i = 0; i < length; i++) {
        byte_ring_put(ring, bytes[i]);
    }
    return 1;
}

int byte_ring_get(byte_ring *ring, uint8_t *byte)
{
    uint8_t tail = ring->tail;
    if (ring->size == 0 || tail == ring->head) {
        return 0;
    }
    *byte = ring->data[tail];
    ring->tail = next_index(ring, tail); /* free the slot after reading it */
    return 1;
}

uint8_t byte_ring_count(const byte_ring *ring)
{
    uint8_t head = ring->head;
    uint8_t tail = ring->tail;
    if (ring->size == 0) {
        return 0;
    }
    return (uint8_t)(head >= tail ? head - tail : ring->size - tail + head);
}

uint8_t byte_ring_free(const byte_ring *ring)
{
    return ring->size == 0 ? 0 : (uint8_t)(ring->size - 1u - byte_ring_count(ring));
}
