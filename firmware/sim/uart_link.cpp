#include "sim/uart_link.hpp"

#include <algorithm>

namespace ronny::sim {

UartLink::UartLink() { byte_ring_init(&ring_, storage_, kUartTxRingSize); }

bool UartLink::robotWrite(const uint8_t *bytes, uint8_t length)
{
    return byte_ring_put_all(&ring_, bytes, length) == 1;
}

void UartLink::pcWrite(const uint8_t *bytes, size_t length) { pcPending_.insert(pcPending_.end(), bytes, bytes + length); }

SimTime UartLink::nextEvent(SimTime now) const
{
    SimTime next = kNever;
    if (txActive_)
        next = std::min(next, txEndsAt_);
    else if (byte_ring_count(&ring_) > 0)
        next = now;
    if (rxActive_)
        next = std::min(next, rxEndsAt_);
    else if (!pcPending_.empty())
        next = now;
    return next;
}

void UartLink::startTx(SimTime now)
{
    uint8_t byte;
    if (txActive_ || !byte_ring_get(&ring_, &byte))
        return;
    txActive_ = true;
    txByte_ = byte;
    txEndsAt_ = now + kUartByteTime;
}

void UartLink::startRx(SimTime now)
{
    if (rxActive_ || pcPending_.empty())
        return;
    rxActive_ = true;
    rxByte_ = pcPending_.front();
    pcPending_.pop_front();
    rxEndsAt_ = now + kUartByteTime;
}

void UartLink::advance(SimTime now, std::vector<uint8_t> &toRobot)
{
    while (txActive_ && txEndsAt_ <= now) {
        txActive_ = false;
        toPc_.push_back(txByte_);
        ++bytesToPc_;
        // Back to back: the next byte starts where this one ended.
        const SimTime ended = txEndsAt_;
        startTx(ended);
    }
    while (rxActive_ && rxEndsAt_ <= now) {
        rxActive_ = false;
        toRobot.push_back(rxByte_);
        const SimTime ended = rxEndsAt_;
        startRx(ended);
    }
    startTx(now);
    startRx(now);
}

std::vector<uint8_t> UartLink::pcRead()
{
    std::vector<uint8_t> bytes;
    bytes.swap(toPc_);
    return bytes;
}

} // namespace ronny::sim
