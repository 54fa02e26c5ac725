#include "core/bus/bus_transmit.h"

#include <string.h>

void bus_transmit_init(bus_transmit *tx)
{
    memset(tx, 0, sizeof *tx);
    bus_queue_init(&tx->queue);
}

int bus_transmit_enqueue(bus_transmit *tx, uint8_t address, const uint8_t *frame,
                         uint8_t length)
{
    return bus_queue_push(&tx->queue, address, frame, length);
}

const bus_frame *bus_transmit_next(const bus_transmit *tx)
{
    return bus_queue_peek(&tx->queue);
}

static int finish_front(bus_transmit *tx)
{
    bus_queue_pop(&tx->queue, 0);
    tx->attempts = 0;
    return 1;
}

int bus_transmit_report(bus_transmit *tx, bus_outcome outcome)
{
    if (bus_queue_count(&tx->queue) == 0) {
        return 0;
    }
    if (outcome == BUS_OUTCOME_SENT) {
        tx->counters.sent++;
        return finish_front(tx);
    }
    if (outcome == BUS_OUTCOME_ARBITRATION_LOST) {
        tx->counters.arbitration_lost++;
    } else {
        tx->counters.nacked++;
    }
    tx->attempts++;
    if (tx->attempts >= BUS_TRANSMIT_MAX_ATTEMPTS) {
        tx->counters.dropped++;
        return finish_front(tx);
    }
    tx->counters.retries++;
    return 0;
}

uint8_t bus_transmit_pending(const bus_transmit *tx)
{
    return bus_queue_count(&tx->queue);
}

uint16_t bus_transmit_rejected(const bus_transmit *tx)
{
    return bus_queue_rejected(&tx->queue);
}
