#include "avr/common/twi.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/twi.h>

#include "avr/common/avr_atomic.h"
#include "core/bus/bus_address.h"
#include "core/bus/bus_queue.h"

/* Written by the main loop only inside atomic sections. */
static bus_transmit transmit;
static bus_queue received;

/* Used by the interrupt only. */
static bus_frame incoming;      /* frame being received as slave */
static uint8_t incoming_broken; /* 1 when it overflowed */
static uint8_t outgoing_index;  /* next byte of the frame being sent */

static volatile uint8_t master_active; /* between our START and STOP */
static volatile uint8_t start_requested;

static twi_counters extra; /* the counters not kept by the bus layer */

/* TWCR values: enabled, interrupt on, acknowledging our addresses. */
#define TWCR_BASE ((uint8_t)((1u << TWEN) | (1u << TWIE) | (1u << TWEA)))
#define TWCR_GO ((uint8_t)(TWCR_BASE | (1u << TWINT)))
#define TWCR_START_BIT ((uint8_t)(1u << TWSTA))
#define TWCR_STOP_BIT ((uint8_t)(1u << TWSTO))

/* The START request bit while frames wait, so a pending send survives
 * whatever the slave side is doing (TWSTA is "don't care" for the slave
 * states and means "START once the bus is free" after them). */
static uint8_t start_bit_if_pending(void)
{
    if (bus_transmit_pending(&transmit) > 0) {
        start_requested = 1;
        return TWCR_START_BIT;
    }
    start_requested = 0;
    return 0;
}

void twi_init(uint8_t own_address, uint32_t f_cpu, uint32_t scl_hz)
{
    uint32_t divider;
    uint8_t state = avr_atomic_begin();
    bus_transmit_init(&transmit);
    bus_queue_init(&received);
    master_active = 0;
    start_requested = 0;
    /* SCL = f_cpu / (16 + 2 * TWBR), prescaler 1; TWBR rounded up so the
     * clock is never above scl_hz. */
    divider = (f_cpu + scl_hz - 1u) / scl_hz;
    TWSR = 0;
    TWBR = (uint8_t)(divider > 16u ? (divider - 16u + 1u) / 2u : 0u);
    TWAR = (uint8_t)((own_address << 1) | (1u << TWGCE));
    TWCR = TWCR_BASE;
    avr_atomic_end(state);
}

/* Our last STOP may still be on the wire (the interrupt requested it just
 * before); rewriting TWCR then could cut it short. It takes one SCL period
 * (2.8 us at 357 kHz); the bound (about 50 us) only matters on a broken bus. */
static void wait_for_stop_to_finish(void)
{
    uint8_t polls = 255;
    while ((TWCR & TWCR_STOP_BIT) && polls > 0) {
        polls--;
    }
}

int twi_send(void *context, uint8_t address, const uint8_t *frame, uint8_t length)
{
    int queued;
    uint8_t state = avr_atomic_begin();
    (void)context;
    queued = bus_transmit_enqueue(&transmit, address, frame, length);
    if (queued && !master_active && !start_requested) {
        wait_for_stop_to_finish();
        /* TWINT written as 0: a pending interrupt is not disturbed; the
         * hardware sends START as soon as the bus is free. */
        start_requested = 1;
        TWCR = (uint8_t)(TWCR_BASE | TWCR_START_BIT);
    }
    if (!queued) {
        extra.transmit_rejected = bus_transmit_rejected(&transmit);
    }
    avr_atomic_end(state);
    return queued;
}

int twi_receive(bus_frame *out)
{
    uint8_t state = avr_atomic_begin();
    int got = bus_queue_pop(&received, out);
    avr_atomic_end(state);
    return got;
}

void twi_get_counters(twi_counters *out)
{
    uint8_t state = avr_atomic_begin();
    *out = extra;
    out->transmit = transmit.counters;
    out->transmit_rejected = bus_transmit_rejected(&transmit);
    out->receive_rejected = bus_queue_rejected(&received);
    avr_atomic_end(state);
}

/* ---- master transmitter ---------------------------------------------------- */

static void master_send_address(void)
{
    const bus_frame *frame = bus_transmit_next(&transmit);
    master_active = 1;
    start_requested = 0;
    if (frame == 0) { /* nothing left (cannot happen): let go of the bus */
        master_active = 0;
        TWCR = (uint8_t)(TWCR_GO | TWCR_STOP_BIT);
        return;
    }
    outgoing_index = 0;
    TWDR = (uint8_t)((frame->address << 1) | TW_WRITE);
    TWCR = TWCR_GO;
}

static void master_send_next_byte(void)
{
    const bus_frame *frame = bus_transmit_next(&transmit);
    if (frame != 0 && outgoing_index < frame->length) {
        TWDR = frame->data[outgoing_index++];
        TWCR = TWCR_GO;
        return;
    }
    /* Every byte acknowledged: STOP, and START again if more wait. */
    bus_transmit_report(&transmit, BUS_OUTCOME_SENT);
    master_active = 0;
    TWCR = (uint8_t)(TWCR_GO | TWCR_STOP_BIT | start_bit_if_pending());
}

static void master_failed(bus_outcome outcome)
{
    bus_transmit_report(&transmit, outcome);
    master_active = 0;
    if (outcome == BUS_OUTCOME_NACK) {
        TWCR = (uint8_t)(TWCR_GO | TWCR_STOP_BIT | start_bit_if_pending());
    } else {
        /* Lost arbitration: the bus belongs to the winner; no STOP. */
        TWCR = (uint8_t)(TWCR_GO | start_bit_if_pending());
    }
}

/* ---- slave receiver -------------------------------------------------------- */

static void slave_begin(uint8_t address)
{
    incoming.address = address;
    incoming.length = 0;
    incoming_broken = 0;
    TWCR = (uint8_t)(TWCR_GO | start_bit_if_pending());
}

static void slave_byte(void)
{
    if (incoming.length < BUS_FRAME_MAX) {
        incoming.data[incoming.length++] = TWDR;
    } else {
        incoming_broken = 1;
    }
    TWCR = (uint8_t)(TWCR_GO | start_bit_if_pending());
}

static void slave_end(void)
{
    if (incoming_broken) {
        extra.receive_too_long++;
    } else if (incoming.length > 0) {
        bus_queue_push(&received, incoming.address, incoming.data, incoming.length);
    }
    incoming.length = 0;
    TWCR = (uint8_t)(TWCR_GO | start_bit_if_pending());
}

ISR(TWI_vect)
{
    switch (TW_STATUS) {
    case TW_START:
    case TW_REP_START:
        master_send_address();
        break;
    case TW_MT_SLA_ACK:
    case TW_MT_DATA_ACK:
        master_send_next_byte();
        break;
    case TW_MT_SLA_NACK:
    case TW_MT_DATA_NACK:
        master_failed(BUS_OUTCOME_NACK);
        break;
    case TW_MT_ARB_LOST:
        master_failed(BUS_OUTCOME_ARBITRATION_LOST);
        break;
    case TW_SR_ARB_LOST_SLA_ACK: /* lost while addressing, and addressed */
        bus_transmit_report(&transmit, BUS_OUTCOME_ARBITRATION_LOST);
        master_active = 0;
        slave_begin(TWAR >> 1);
        break;
    case TW_SR_ARB_LOST_GCALL_ACK:
        bus_transmit_report(&transmit, BUS_OUTCOME_ARBITRATION_LOST);
        master_active = 0;
        slave_begin(BUS_ADDRESS_GENERAL_CALL);
        break;
    case TW_SR_SLA_ACK:
        slave_begin(TWAR >> 1);
        break;
    case TW_SR_GCALL_ACK:
        slave_begin(BUS_ADDRESS_GENERAL_CALL);
        break;
    case TW_SR_DATA_ACK:
    case TW_SR_GCALL_DATA_ACK:
    case TW_SR_DATA_NACK:
    case TW_SR_GCALL_DATA_NACK:
        slave_byte();
        break;
    case TW_SR_STOP:
        slave_end();
        break;
    case TW_BUS_ERROR:
        /* Release the lines; a frame in flight counts as a lost try. */
        extra.bus_errors++;
        if (master_active) {
            bus_transmit_report(&transmit, BUS_OUTCOME_ARBITRATION_LOST);
            master_active = 0;
        }
        TWCR = (uint8_t)(TWCR_GO | TWCR_STOP_BIT); /* internal reset only */
        TWCR = (uint8_t)(TWCR_BASE | start_bit_if_pending());
        break;
    default:
        /* Slave-transmitter states: nobody reads from a unit. Answer with
         * a last byte and go back to listening. */
        TWDR = 0xFF;
        TWCR = (uint8_t)(TWCR_GO | start_bit_if_pending());
        break;
    }
}
