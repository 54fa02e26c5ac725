// A passive listener on the I2C wires, like a logic analyser: decodes
// START, the address byte, data bytes with their acknowledge bits, repeated
// START and STOP from the line changes alone. The tests and the bench use it
// to see what really crossed the bus.
#ifndef RONNY_EMU_I2C_MONITOR_HPP
#define RONNY_EMU_I2C_MONITOR_HPP

#include <cstdint>
#include <deque>
#include <vector>

#include "emu/i2c_wire.hpp"

namespace ronny::emu {

struct I2cTransfer {
    SimTime start = 0;
    SimTime end = 0;
    uint8_t addressByte = 0;       // 7-bit address << 1 | R/W
    std::vector<uint8_t> data;     // bytes after the address
    std::vector<bool> acknowledged; // per byte, the address byte first
    bool endedByStop = false;      // false: a repeated START (or a bus error) ended it
    int clockRises = 0;            // SCL rising edges between START and the end

    uint8_t address() const { return addressByte >> 1; }
    bool read() const { return addressByte & 1; }
    // Every byte (address included) acknowledged.
    bool complete() const;
};

class I2cMonitor : public I2cWire::Device {
public:
    explicit I2cMonitor(I2cWire &wire);

    void linesChanged(SimTime now, bool sclBefore, bool sdaBefore) override;

    // The transfers seen, oldest first: all of them up to the log limit,
    // then the most recent ones (a robot that runs for hours keeps a
    // bounded log; the totals below count everything).
    const std::deque<I2cTransfer> &transfers() const { return transfers_; }
    void setLogLimit(size_t limit) { logLimit_ = limit; }
    uint64_t transfersTotal() const { return total_; }
    uint64_t incompleteTotal() const { return incomplete_; }
    // Times of SCL rising edges (kept only when asked, for timing tests).
    void recordClock(bool on) { recordClock_ = on; }
    const std::vector<SimTime> &clockRises() const { return rises_; }
    SimTime busyTime() const { return busyTime_; }
    bool inTransfer() const { return inTransfer_; }
    void clear();

private:
    void begin(SimTime now);
    void finish(SimTime now, bool byStop);

    I2cWire &wire_;
    bool inTransfer_ = false;
    I2cTransfer current_;
    int bits_ = 0;
    uint8_t shift_ = 0;
    std::deque<I2cTransfer> transfers_;
    size_t logLimit_ = 20000;
    uint64_t total_ = 0, incomplete_ = 0;
    bool recordClock_ = false;
    std::vector<SimTime> rises_;
    SimTime busyTime_ = 0;
};

} // namespace ronny::emu

#endif
