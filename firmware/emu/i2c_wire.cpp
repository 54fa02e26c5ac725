#include "emu/i2c_wire.hpp"

#include <algorithm>

namespace ronny::emu {

int I2cWire::attach(Device *device)
{
    devices_.push_back(device);
    sclLow_.push_back(0);
    sdaLow_.push_back(0);
    return static_cast<int>(devices_.size() - 1);
}

void I2cWire::pullScl(int handle, bool low, SimTime now)
{
    sclLow_[static_cast<size_t>(handle)] = low ? 1 : 0;
    settle(now);
}

void I2cWire::pullSda(int handle, bool low, SimTime now)
{
    sdaLow_[static_cast<size_t>(handle)] = low ? 1 : 0;
    settle(now);
}

void I2cWire::settle(SimTime now)
{
    // A change made while the devices are being told is picked up by the
    // loop below once the current round is over.
    if (settling_)
        return;
    settling_ = true;
    for (;;) {
        const bool scl = std::none_of(sclLow_.begin(), sclLow_.end(), [](uint8_t low) { return low != 0; });
        const bool sda = std::none_of(sdaLow_.begin(), sdaLow_.end(), [](uint8_t low) { return low != 0; });
        if (scl == scl_ && sda == sda_)
            break;
        const bool sclBefore = scl_, sdaBefore = sda_;
        scl_ = scl;
        sda_ = sda;
        for (Device *device : devices_)
            device->linesChanged(now, sclBefore, sdaBefore);
    }
    settling_ = false;
}

} // namespace ronny::emu
