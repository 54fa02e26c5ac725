#include "sim/i2c_bus.hpp"

#include <algorithm>

extern "C" {
#include "core/bus/bus_address.h"
}

namespace ronny::sim {

namespace {

// The bytes a master puts on the wire: SLA+W, then the frame.
bool wireLess(const bus_frame &a, const bus_frame &b)
{
    const uint8_t slaA = static_cast<uint8_t>(a.address << 1);
    const uint8_t slaB = static_cast<uint8_t>(b.address << 1);
    if (slaA != slaB)
        return slaA < slaB;
    return std::lexicographical_compare(a.data, a.data + a.length, b.data, b.data + b.length);
}

int unitOfAddress(uint8_t address)
{
    ronny_module module;
    if (!bus_module_of_address(address, &module))
        return -1;
    switch (module) {
    case RONNY_MODULE_CONTROL: return static_cast<int>(Unit::Control);
    case RONNY_MODULE_SENSOR: return static_cast<int>(Unit::Sensor);
    case RONNY_MODULE_COMM: return static_cast<int>(Unit::Comm);
    default: return -1;
    }
}

} // namespace

I2cBus::I2cBus()
{
    for (int i = 0; i < kUnitCount; ++i) {
        bus_transmit_init(&tx_[static_cast<size_t>(i)]);
        bus_queue_init(&rx_[static_cast<size_t>(i)]);
    }
}

SimTime I2cBus::nextEvent(SimTime now) const
{
    if (active_)
        return endsAt_;
    for (const bus_transmit &tx : tx_)
        if (bus_transmit_next(&tx))
            return now;
    return kNever;
}

bool I2cBus::advance(SimTime now)
{
    bool delivered = false;
    if (active_ && endsAt_ <= now)
        delivered = finish();
    if (!active_)
        start(now);
    return delivered;
}

int I2cBus::arbitrate(int *contenders) const
{
    int winner = -1;
    *contenders = 0;
    for (int i = 0; i < kUnitCount; ++i) {
        const bus_frame *frame = bus_transmit_next(&tx_[static_cast<size_t>(i)]);
        if (!frame)
            continue;
        ++*contenders;
        if (winner < 0 || wireLess(*frame, *bus_transmit_next(&tx_[static_cast<size_t>(winner)])))
            winner = i;
    }
    return winner;
}

void I2cBus::start(SimTime now)
{
    int contenders = 0;
    const int winner = arbitrate(&contenders);
    if (winner < 0)
        return;
    if (contenders > 1) {
        ++counters_.arbitrations;
        // The losers notice at the first differing bit and retry once the bus is free.
        for (int i = 0; i < kUnitCount; ++i)
            if (i != winner && bus_transmit_next(&tx_[static_cast<size_t>(i)]))
                bus_transmit_report(&tx_[static_cast<size_t>(i)], BUS_OUTCOME_ARBITRATION_LOST);
    }
    frame_ = *bus_transmit_next(&tx_[static_cast<size_t>(winner)]);
    sender_ = winner;
    active_ = true;
    if (frame_.address == BUS_ADDRESS_GENERAL_CALL) {
        acknowledged_ = true;
    } else {
        const int receiver = unitOfAddress(frame_.address);
        acknowledged_ = receiver >= 0 && receiver != winner &&
                        !bus_queue_is_full(&rx_[static_cast<size_t>(receiver)]);
    }
    // A refused address ends the transaction after the address byte.
    const SimTime duration = i2cTransactionTime(acknowledged_ ? frame_.length : 0);
    endsAt_ = now + duration;
    counters_.busyTime += duration;
}

bool I2cBus::finish()
{
    active_ = false;
    bus_transmit &tx = tx_[static_cast<size_t>(sender_)];
    if (!acknowledged_) {
        ++counters_.nacks;
        bus_transmit_report(&tx, BUS_OUTCOME_NACK);
        return false;
    }
    bool delivered = false;
    for (int i = 0; i < kUnitCount; ++i) {
        const bool addressed = frame_.address == BUS_ADDRESS_GENERAL_CALL
                                   ? i != sender_
                                   : i == unitOfAddress(frame_.address);
        if (!addressed)
            continue;
        if (bus_queue_push(&rx_[static_cast<size_t>(i)], frame_.address, frame_.data, frame_.length))
            delivered = true;
        else
            ++counters_.generalCallMisses;
    }
    ++counters_.transactions;
    bus_transmit_report(&tx, BUS_OUTCOME_SENT);
    return delivered;
}

} // namespace ronny::sim
