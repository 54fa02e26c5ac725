#include "tests/firmware/emu/twi_test_bench.hpp"

#include <algorithm>

#include "emu/atmega1284p.hpp"

namespace ronny::emu::test {

using namespace twi_status;

namespace {
constexpr uint8_t kEnable = (1u << mega::kTwen) | (1u << mega::kTwie) | (1u << mega::kTwea);
constexpr uint8_t kInt = 1u << mega::kTwint;
constexpr uint8_t kSta = 1u << mega::kTwsta;
constexpr uint8_t kSto = 1u << mega::kTwsto;
} // namespace

BusUnit::BusUnit(TwiBench &bench, std::string name, uint32_t hz, uint8_t twbr, uint8_t ownAddress, bool generalCall)
    : bench_(bench), hz_(hz), twi_(std::make_unique<TwiController>(std::move(name), *this, bench.wire))
{
    twi_->twbr = twbr;
    twi_->twar = static_cast<uint8_t>((ownAddress << 1) | (generalCall ? 1 : 0));
    twi_->onStatus = [this](uint8_t status, SimTime) { statuses_.push_back(status); };
    write(kEnable);
}

void BusUnit::scheduleOnBus(SimTime at, std::function<void()> action)
{
    bench_.queue.schedule(std::max(at, bench_.now), std::move(action));
}

void BusUnit::twiInterrupt(bool requested)
{
    if (!requested || routineDue_)
        return;
    routineDue_ = true;
    bench_.queue.schedule(bench_.now + latency, [this] {
        routineDue_ = false;
        if (twi_->interruptFlag())
            routine(twi_->status());
    });
}

void BusUnit::write(uint8_t twcr) { twi_->writeTwcr(twcr, bench_.now); }

uint8_t BusUnit::go(bool startAgain) const
{
    return static_cast<uint8_t>(kInt | kEnable | (startAgain && !queue_.empty() ? kSta : 0));
}

void BusUnit::send(const Frame &frame)
{
    queue_.push_back(frame);
    if (queue_.size() == 1)
        write(kEnable | kSta);
}

void BusUnit::routine(uint8_t status)
{
    switch (status) {
    case kStart:
    case kRepeatedStart:
        index_ = 0;
        twi_->writeTwdr(static_cast<uint8_t>((queue_.front().address << 1) | (queue_.front().read ? 1 : 0)));
        write(kInt | kEnable);
        return;
    case kMtSlaAck:
    case kMtDataAck:
        if (index_ < queue_.front().bytes.size()) {
            twi_->writeTwdr(queue_.front().bytes[index_++]);
            write(kInt | kEnable);
            return;
        }
        sent_.push_back(queue_.front());
        queue_.pop_front();
        write(static_cast<uint8_t>(go(true) | kSto));
        return;
    case kMtSlaNack:
    case kMtDataNack:
    case kMrSlaNack:
        ++retries_;
        write(static_cast<uint8_t>(go(true) | kSto));
        return;
    case kArbitrationLost:
        ++retries_;
        write(go(true));
        return;
    case kMrSlaAck:
        incoming_ = Frame{queue_.front().address, {}, true};
        write(static_cast<uint8_t>(queue_.front().bytes.size() > 1 ? kInt | kEnable : kInt | (kEnable & ~(1u << mega::kTwea))));
        return;
    case kMrDataAck:
    case kMrDataNack: {
        incoming_.bytes.push_back(twi_->readTwdr());
        const size_t want = queue_.front().bytes.size();
        if (status == kMrDataNack || incoming_.bytes.size() >= want) {
            sent_.push_back(incoming_);
            queue_.pop_front();
            write(static_cast<uint8_t>(go(true) | kSto));
        } else {
            const bool more = incoming_.bytes.size() + 1 < want;
            write(static_cast<uint8_t>(more ? kInt | kEnable : kInt | (kEnable & ~(1u << mega::kTwea))));
        }
        return;
    }
    case kSrArbLostSlaAck:
    case kSrArbLostGcallAck:
        ++retries_;
        [[fallthrough]];
    case kSrSlaAck:
    case kSrGcallAck:
        incoming_ = Frame{static_cast<uint8_t>(status == kSrGcallAck || status == kSrArbLostGcallAck ? 0 : twi_->twar >> 1), {}, false};
        write(go(true));
        return;
    case kSrDataAck:
    case kSrGcallDataAck:
    case kSrDataNack:
    case kSrGcallDataNack: {
        incoming_.bytes.push_back(twi_->readTwdr());
        const bool room = static_cast<int>(incoming_.bytes.size()) < acceptBytes;
        uint8_t next = go(true);
        if (!room)
            next = static_cast<uint8_t>(next & ~(1u << mega::kTwea));
        write(next);
        return;
    }
    case kSrStop:
        received_.push_back(incoming_);
        write(go(true));
        return;
    case kStArbLostSlaAck:
        ++retries_;
        [[fallthrough]];
    case kStSlaAck:
        replyIndex_ = 0;
        [[fallthrough]];
    case kStDataAck: {
        const uint8_t byte = replyIndex_ < slaveReply.size() ? slaveReply[replyIndex_] : 0xFF;
        ++replyIndex_;
        twi_->writeTwdr(byte);
        const bool last = replyIndex_ >= slaveReply.size();
        write(static_cast<uint8_t>(last ? kInt | (kEnable & ~(1u << mega::kTwea)) : kInt | kEnable));
        return;
    }
    case kStDataNack:
    case kStLastDataAck:
        write(go(true));
        return;
    case kBusError:
        write(static_cast<uint8_t>(go(true) | kSto));
        return;
    default:
        write(go(true));
        return;
    }
}

BusUnit &TwiBench::add(const std::string &name, uint32_t hz, uint8_t twbr, uint8_t ownAddress, bool generalCall)
{
    units.push_back(std::make_unique<BusUnit>(*this, name, hz, twbr, ownAddress, generalCall));
    runFor(kUs); // the enable takes effect
    return *units.back();
}

void TwiBench::runFor(SimTime duration)
{
    const SimTime until = now + duration;
    while (queue.next() <= until) {
        now = queue.next();
        queue.runDue(now);
    }
    now = until;
}

void TwiBench::runUntilQuiet(SimTime limit)
{
    const SimTime until = now + limit;
    while (!queue.empty() && queue.next() <= until) {
        now = queue.next();
        queue.runDue(now);
    }
}

} // namespace ronny::emu::test
