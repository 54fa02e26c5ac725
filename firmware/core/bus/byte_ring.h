/*
 * A ring buffer of bytes for one producer and one consumer, e.g. a UART
 * interrupt and the main loop (the comm unit's UART, the sensor unit's
 * encoder events). The caller provides the storage (no heap).
 *
 * Safe without locks when one side only puts and the other only gets: each
 * index is a single byte written by one side only, and all accesses go
 * through volatile so the compiler keeps the order "data, then index".
 * One slot stays empty to tell full from empty: a ring of storage size N
 * holds N - 1 bytes.
 */
#ifndef RONNY_BYTE_RING_H
#define RONNY_BYTE_RING_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    volatile uint8_t *data;
    uint8_t size;          /* storage bytes, 2..255 */
    volatile uint8_t head; /* next slot to write (producer only) */
    volatile uint8_t tail; /* next slot to read (consumer only) */
    volatile uint16_t overflows; /* bytes refused because the ring was full (producer) */
} byte_ring;

/* Uses storage[0..size-1]. Returns 0 (ring unusable, every put refused)
 * when storage is NULL or size is below 2. */
int byte_ring_init(byte_ring *ring, volatile uint8_t *storage, uint8_t size);

/* Producer side. Returns 0 and counts an overflow when full. */
int byte_ring_put(byte_ring *ring, uint8_t byte);

/* Producer side: all length bytes or none. Returns 1 when they went in;
 * 0 (one overflow counted) when there is not room for all of them. */
int byte_ring_put_all(byte_ring *ring, const uint8_t *bytes, uint8_t length);

/* Consumer side. Returns 0 when empty. */
int byte_ring_get(byte_ring *ring, uint8_t *byte);

uint8_t byte_ring_count(const byte_ring *ring);
uint8_t byte_ring_free(const byte_ring *ring);

#ifdef __cplusplus
}
#endif

#endif /* RONNY_BYTE_RING_H */
