#include "avr/common/uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "avr/common/avr_atomic.h"
#include "core/bus/byte_ring.h"

/* Each ring has one producer and one consumer (ISR / main loop), which
 * byte_ring handles without locks. */
static volatile uint8_t rx_storage[UART_RX_RING_SIZE];
static volatile uint8_t tx_storage[UART_TX_RING_SIZE];
static byte_ring rx_ring;
static byte_ring tx_ring;
static volatile uint16_t frame_errors;
static volatile uint16_t data_overruns;

ISR(USART0_RX_vect)
{
    uint8_t status = UCSR0A; /* read before UDR0: the flags belong to it */
    uint8_t byte = UDR0;
    if (status & (1u << DOR0)) {
        data_overruns++;
    }
    if (status & (1u << FE0)) {
        frame_errors++;
        return;
    }
    byte_ring_put(&rx_ring, byte);
}

ISR(USART0_UDRE_vect)
{
    uint8_t byte;
    if (byte_ring_get(&tx_ring, &byte)) {
        UDR0 = byte;
    } else {
        UCSR0B &= (uint8_t)~(1u << UDRIE0); /* nothing left: stop asking */
    }
}

void uart_init(uint32_t f_cpu, uint32_t baud)
{
    uint8_t state = avr_atomic_begin();
    uint16_t ubrr = (uint16_t)((f_cpu + 8u * baud) / (16u * baud) - 1u);
    byte_ring_init(&rx_ring, rx_storage, UART_RX_RING_SIZE);
    byte_ring_init(&tx_ring, tx_storage, UART_TX_RING_SIZE);
    UBRR0H = (uint8_t)(ubrr >> 8);
    UBRR0L = (uint8_t)ubrr;
    UCSR0A = 0;
    UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00)); /* 8 data, no parity, 1 stop */
    UCSR0B = (uint8_t)((1u << RXEN0) | (1u << TXEN0) | (1u << RXCIE0));
    avr_atomic_end(state);
}

int uart_write(void *context, const uint8_t *bytes, uint8_t length)
{
    (void)context;
    if (!byte_ring_put_all(&tx_ring, bytes, length)) {
        return 0;
    }
    UCSR0B |= (uint8_t)(1u << UDRIE0); /* the ISR takes it from here */
    return 1;
}

int uart_read(uint8_t *byte)
{
    return byte_ring_get(&rx_ring, byte);
}

void uart_get_counters(uart_counters *out)
{
    uint8_t state = avr_atomic_begin();
    out->rx_overflows = rx_ring.overflows;
    out->tx_overflows = tx_ring.overflows;
    out->frame_errors = frame_errors;
    out->data_overruns = data_overruns;
    avr_atomic_end(state);
}
