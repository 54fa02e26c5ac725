// The two wires of the robot's I2C bus, SCL and SDA, as open-drain lines
// with pull-ups: a line is high unless some device pulls it low (wired
// AND). Every TWI on the bus, and any passive listener, is told of each
// change of the lines in the order they were attached; a device may change
// its own outputs while being told, and the others then hear of that change
// after the current round.
#ifndef RONNY_EMU_I2C_WIRE_HPP
#define RONNY_EMU_I2C_WIRE_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/sim_time.hpp"

namespace ronny::emu {

using sim::SimTime;

class I2cWire {
public:
    class Device {
    public:
        virtual ~Device() = default;
        // The lines changed at `now`; `scl`/`sda` are the levels before.
        virtual void linesChanged(SimTime now, bool sclBefore, bool sdaBefore) = 0;
    };

    // Returns the handle the device drives with.
    int attach(Device *device);

    void pullScl(int handle, bool low, SimTime now);
    void pullSda(int handle, bool low, SimTime now);

    bool scl() const { return scl_; }
    bool sda() const { return sda_; }
    // Whether this device itself pulls the line low.
    bool pullsScl(int handle) const { return sclLow_[static_cast<size_t>(handle)] != 0; }
    bool pullsSda(int handle) const { return sdaLow_[static_cast<size_t>(handle)] != 0; }

private:
    void settle(SimTime now);

    std::vector<Device *> devices_;
    std::vector<uint8_t> sclLow_, sdaLow_;
    bool scl_ = true, sda_ = true;
    bool settling_ = false;
};

} // namespace ronny::emu

#endif
