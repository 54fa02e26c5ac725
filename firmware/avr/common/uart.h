/*
 * Interrupt-driven USART0, 8N1, with a receive and a transmit ring
 * (firmware/core/bus/byte_ring.h). The receive interrupt only stores the
 * byte; the data-register-empty interrupt sends the transmit ring. The comm
 * unit talks to the Bluetooth module with it at 115200 baud, which 18.432
 * MHz divides exactly (UBRR 9, 0.0 % error).
 */
#ifndef RONNY_AVR_UART_H
#define RONNY_AVR_UART_H

#include <stdint.h>

#define UART_BAUD 115200ul
#define UART_RX_RING_SIZE 64u
#define UART_TX_RING_SIZE 192u

typedef struct {
    uint16_t rx_overflows;  /* received bytes lost: ring full */
    uint16_t tx_overflows;  /* uart_write calls refused: ring full */
    uint16_t frame_errors;  /* bytes received with a framing error (dropped) */
    uint16_t data_overruns; /* hardware overruns (bytes lost before the ISR) */
} uart_counters;

/* 8N1 at baud (normal speed, UBRR rounded to nearest). */
void uart_init(uint32_t f_cpu, uint32_t baud);

/* Queues all length bytes or none. Returns 1 when queued. Main loop only.
 * The signature fits comm_unit_outputs.uart_write (context unused). */
int uart_write(void *context, const uint8_t *bytes, uint8_t length);

/* Takes one received byte. Returns 0 when none is waiting. Main loop only. */
int uart_read(uint8_t *byte);

void uart_get_counters(uart_counters *out);

#endif /* RONNY_AVR_UART_H */
