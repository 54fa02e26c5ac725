#include "emu/twi_port.hpp"

#include <algorithm>

namespace ronny::emu {

TwiPort::TwiPort(Chip &chip, I2cWire &wire, BusClock &clock)
    : chip_(chip), clock_(clock), twi_(std::make_unique<TwiController>(chip.unit(), *this, wire)),
      line_(std::make_unique<InterruptLine>(chip, mega::vector::kTwi, RegisterBit{mega::kTwcr, mega::kTwie},
                                            RegisterBit{}))
{
    TwiController &twi = *twi_;
    chip_.reg(mega::kTwcr) = 0; // holds only the enable bit the core reads
    chip_.onRead(mega::kTwbr, [&twi] { return twi.twbr; });
    chip_.onWrite(mega::kTwbr, [&twi](uint8_t value) { twi.twbr = value; });
    chip_.onRead(mega::kTwar, [&twi] { return twi.twar; });
    chip_.onWrite(mega::kTwar, [&twi](uint8_t value) { twi.twar = value; });
    chip_.onRead(mega::kTwamr, [&twi] { return twi.twamr; });
    chip_.onWrite(mega::kTwamr, [&twi](uint8_t value) { twi.twamr = static_cast<uint8_t>(value & 0xFE); });
    chip_.onRead(mega::kTwsr, [&twi] { return twi.readTwsr(); });
    chip_.onWrite(mega::kTwsr, [&twi](uint8_t value) { twi.writeTwsr(value); });
    chip_.onRead(mega::kTwdr, [&twi] { return twi.readTwdr(); });
    chip_.onWrite(mega::kTwdr, [&twi](uint8_t value) { twi.writeTwdr(value); });
    chip_.onRead(mega::kTwcr, [&twi] { return twi.readTwcr(); });
    chip_.onWrite(mega::kTwcr, [this, &twi](uint8_t value) {
        // The core reads the enable bit (TWIE) from the register itself.
        chip_.reg(mega::kTwcr) = value;
        twi.writeTwcr(value, chip_.now());
    });
}

void TwiPort::scheduleOnBus(SimTime at, std::function<void()> action)
{
    clock_.atBusTime(std::max(at, clock_.busNow()), std::move(action));
}

} // namespace ronny::emu
