// The simulated I2C bus between the three units: multi-master, 357 kbit/s,
// one transaction at a time. Each unit sends from its own transmit queue
// (the firmware's bus_transmit, with its retry rule) and receives into its
// own receive queue (bus_queue). A transaction takes its real time on the
// wire; units that start together (all that wait when the bus becomes free)
// arbitrate bit by bit as I2C does: the lowest byte sequence wins, so a
// general call (address 0) beats any direct message. A direct message to a
// unit whose receive queue is full is not acknowledged (NACK).
#ifndef RONNY_SIM_I2C_BUS_HPP
#define RONNY_SIM_I2C_BUS_HPP

#include <array>
#include <cstdint>

#include "sim/sim_time.hpp"

extern "C" {
#include "core/bus/bus_queue.h"
#include "core/bus/bus_transmit.h"
}

namespace ronny::sim {

enum class Unit { Control = 0, Sensor = 1, Comm = 2 };
constexpr int kUnitCount = 3;
constexpr Unit kAllUnits[kUnitCount] = {Unit::Control, Unit::Sensor, Unit::Comm};

// One bit at the 2015 bus clock, 357 kHz (TWBR 20 at 20 MHz; the comm
// unit's 354 kHz differs by 1 %).
constexpr SimTime kI2cBitTime = 2800;

// Wire time of a transaction with `bytes` bytes after the address: START,
// address + ACK, each byte + ACK, STOP, and the bus-free time before the next START.
constexpr SimTime i2cTransactionTime(int bytes) { return kI2cBitTime * (1 + 9 * (1 + bytes) + 1 + 1); }

struct I2cCounters {
    uint32_t transactions = 0;      // frames that completed (acknowledged)
    uint32_t arbitrations = 0;      // transactions that began with more than one master
    uint32_t nacks = 0;             // direct frames refused by a full receive queue
    uint32_t generalCallMisses = 0; // general-call deliveries a full receiver missed
    SimTime busyTime = 0;           // time the bus was in use
};

class I2cBus {
public:
    I2cBus();

    bus_transmit &transmitter(Unit unit) { return tx_[index(unit)]; }
    bus_queue &receiver(Unit unit) { return rx_[index(unit)]; }
    const bus_transmit &transmitter(Unit unit) const { return tx_[index(unit)]; }

    // When the bus next has something to do: the end of the transaction on
    // the wire, or `now` when it is free and a frame waits; kNever otherwise.
    SimTime nextEvent(SimTime now) const;

    // Finishes the transaction that ends at or before `now` (delivering its
    // frame) and starts the next one if a frame waits. Returns true when a
    // frame was delivered into a receive queue.
    bool advance(SimTime now);

    bool busy() const { return active_; }
    const I2cCounters &counters() const { return counters_; }

private:
    static int index(Unit unit) { return static_cast<int>(unit); }
    void start(SimTime now);
    bool finish();
    // Which of the waiting units wins arbitration (-1 when none waits).
    int arbitrate(int *contenders) const;

    std::array<bus_transmit, kUnitCount> tx_;
    std::array<bus_queue, kUnitCount> rx_;
    bool active_ = false;
    int sender_ = -1;
    bool acknowledged_ = false;
    bus_frame frame_{};
    SimTime endsAt_ = 0;
    I2cCounters counters_;
};

} // namespace ronny::sim

#endif
