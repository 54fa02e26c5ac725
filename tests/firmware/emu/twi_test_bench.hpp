// A bench for the TWI model: several TWIs on one pair of wires, each with a
// small interrupt routine written from the datasheet's flow charts (master
// transmitter and receiver, slave receiver and transmitter), and a clock
// that runs the bus's events. No CPU, no simavr: only the bus side.
#ifndef RONNY_TESTS_EMU_TWI_TEST_BENCH_HPP
#define RONNY_TESTS_EMU_TWI_TEST_BENCH_HPP

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "emu/event_queue.hpp"
#include "emu/i2c_monitor.hpp"
#include "emu/twi_controller.hpp"

namespace ronny::emu::test {

constexpr SimTime kUs = 1000;

struct Frame {
    uint8_t address = 0; // 7-bit
    std::vector<uint8_t> bytes;
    bool read = false;   // master receiver: bytes.size() is how many to read
    bool operator==(const Frame &o) const { return address == o.address && bytes == o.bytes && read == o.read; }
};

class TwiBench;

// One unit: a TWI and the routine that answers its interrupts.
class BusUnit : public TwiHost {
public:
    BusUnit(TwiBench &bench, std::string name, uint32_t hz, uint8_t twbr, uint8_t ownAddress, bool generalCall);

    // Queues a frame; starts at once when idle.
    void send(const Frame &frame);
    // Bytes this unit answers a master receiver with.
    std::vector<uint8_t> slaveReply;
    // How long the routine takes to answer an interrupt.
    SimTime latency = 2 * kUs;
    // Refuse further data bytes after this many (slave receiver, TWEA = 0).
    int acceptBytes = 1000;

    TwiController &twi() { return *twi_; }
    const std::vector<uint8_t> &statuses() const { return statuses_; }
    const std::vector<Frame> &received() const { return received_; }
    const std::vector<Frame> &sent() const { return sent_; }
    int retries() const { return retries_; }

    uint32_t cpuHz() const override { return hz_; }
    void scheduleOnBus(SimTime at, std::function<void()> action) override;
    void twiInterrupt(bool requested) override;

private:
    void routine(uint8_t status);
    void write(uint8_t twcr);
    uint8_t go(bool startAgain) const;

    TwiBench &bench_;
    uint32_t hz_;
    std::unique_ptr<TwiController> twi_;
    bool routineDue_ = false;
    std::deque<Frame> queue_;
    size_t index_ = 0;        // next byte of queue_.front()
    Frame incoming_;
    size_t replyIndex_ = 0;
    int retries_ = 0;
    std::vector<uint8_t> statuses_;
    std::vector<Frame> received_;
    std::vector<Frame> sent_;
};

class TwiBench {
public:
    TwiBench() : monitor(wire) {}
    BusUnit &add(const std::string &name, uint32_t hz, uint8_t twbr, uint8_t ownAddress, bool generalCall = true);
    void runFor(SimTime duration);
    void runUntilQuiet(SimTime limit = 100000 * kUs);

    EventQueue<SimTime> queue;
    SimTime now = 0;
    I2cWire wire;
    I2cMonitor monitor;
    std::vector<std::unique_ptr<BusUnit>> units;
};

} // namespace ronny::emu::test

#endif
