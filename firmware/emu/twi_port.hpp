// A TwiController (twi_controller.hpp) wired into a chip: the six TWI
// registers, the TWI interrupt, and the bus's clock (the controller acts on
// the robot's shared time, the CPU writes at its own).
#ifndef RONNY_EMU_TWI_PORT_HPP
#define RONNY_EMU_TWI_PORT_HPP

#include <functional>
#include <memory>

#include "emu/chip.hpp"
#include "emu/twi_controller.hpp"

namespace ronny::emu {

// The clock the bus runs on, shared by every chip on it.
class BusClock {
public:
    virtual ~BusClock() = default;
    virtual SimTime busNow() const = 0;
    virtual void atBusTime(SimTime at, std::function<void()> action) = 0;
};

class TwiPort : public TwiHost {
public:
    TwiPort(Chip &chip, I2cWire &wire, BusClock &clock);

    TwiController &controller() { return *twi_; }
    const TwiController &controller() const { return *twi_; }

    uint32_t cpuHz() const override { return chip_.frequencyHz(); }
    void scheduleOnBus(SimTime at, std::function<void()> action) override;
    void twiInterrupt(bool requested) override { line_->setRequest(requested); }

private:
    Chip &chip_;
    BusClock &clock_;
    std::unique_ptr<TwiController> twi_;
    std::unique_ptr<InterruptLine> line_;
};

} // namespace ronny::emu

#endif
