#include "emu/i2c_monitor.hpp"

#include <algorithm>

namespace ronny::emu {

bool I2cTransfer::complete() const
{
    return !acknowledged.empty() && std::all_of(acknowledged.begin(), acknowledged.end(), [](bool a) { return a; });
}

I2cMonitor::I2cMonitor(I2cWire &wire) : wire_(wire) { wire_.attach(this); }

void I2cMonitor::clear()
{
    transfers_.clear();
    rises_.clear();
    busyTime_ = 0;
    total_ = incomplete_ = 0;
}

void I2cMonitor::begin(SimTime now)
{
    current_ = I2cTransfer{};
    current_.start = now;
    inTransfer_ = true;
    bits_ = 0;
    shift_ = 0;
}

void I2cMonitor::finish(SimTime now, bool byStop)
{
    current_.end = now;
    current_.endedByStop = byStop;
    busyTime_ += now - current_.start;
    ++total_;
    incomplete_ += current_.complete() ? 0 : 1;
    transfers_.push_back(current_);
    while (transfers_.size() > logLimit_)
        transfers_.pop_front();
    inTransfer_ = false;
}

void I2cMonitor::linesChanged(SimTime now, bool sclBefore, bool sdaBefore)
{
    const bool scl = wire_.scl(), sda = wire_.sda();
    if (!sclBefore && scl) {
        if (recordClock_)
            rises_.push_back(now);
        if (!inTransfer_)
            return;
        ++current_.clockRises;
        if (bits_ < 8) {
            shift_ = static_cast<uint8_t>((shift_ << 1) | (sda ? 1 : 0));
            ++bits_;
        } else {
            const bool first = current_.acknowledged.empty();
            if (first)
                current_.addressByte = shift_;
            else
                current_.data.push_back(shift_);
            current_.acknowledged.push_back(!sda);
            bits_ = 0;
            shift_ = 0;
        }
        return;
    }
    if (scl && sclBefore && sda != sdaBefore) {
        if (!sda) { // START or repeated START
            if (inTransfer_)
                finish(now, false);
            begin(now);
        } else if (inTransfer_) {
            finish(now, true);
        }
    }
}

} // namespace ronny::emu
