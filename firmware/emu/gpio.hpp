// The four 8-bit ports of the ATmega1284P (PORTx, DDRx, PINx, the pull-up
// disable bit PUD) with the level of every pin: an output shows its PORT
// bit, unless a peripheral has taken the pin over (a timer's compare output,
// the USART's TXD); an input shows what the outside world drives, or its
// pull-up. Writing 1 to a PIN bit toggles the PORT bit. Every change of a
// pin's level goes to the listeners with the CPU cycle it happened at.
//
// Also here: the external interrupts INT0..INT2 (EICRA, EIMSK, EIFR) and
// the pin-change interrupts PCINT0..31 (PCICR, PCIFR, PCMSK0..3), which
// watch those levels.
#ifndef RONNY_EMU_GPIO_HPP
#define RONNY_EMU_GPIO_HPP

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "emu/chip.hpp"

namespace ronny::emu {

struct Pin {
    int port = 0; // 0 = A .. 3 = D
    int bit = 0;
    bool operator==(const Pin &o) const { return port == o.port && bit == o.bit; }
};

namespace pins {
constexpr Pin pa(int bit) { return {0, bit}; }
constexpr Pin pb(int bit) { return {1, bit}; }
constexpr Pin pc(int bit) { return {2, bit}; }
constexpr Pin pd(int bit) { return {3, bit}; }
} // namespace pins

// What the world does to an input pin.
enum class Drive : uint8_t { Floating, Low, High };

class Gpio {
public:
    using Listener = std::function<void(Pin pin, bool level, uint64_t cycle)>;

    explicit Gpio(Chip &chip);

    // The world side.
    void drive(Pin pin, Drive drive);
    bool level(Pin pin) const;
    void listen(Listener listener) { listeners_.push_back(std::move(listener)); }
    // Whether the firmware made the pin an output.
    bool isOutput(Pin pin) const;

    // The peripheral side: take a pin over (its level then comes from the
    // peripheral while the pin is an output, or always when the peripheral
    // also overrides the direction, as the USART's TXD does) or give it back.
    void takeOver(Pin pin, bool active, bool level, bool overridesDirection = false);
    // An input a peripheral reads whatever DDR says (RXD with RXEN).
    void forceInput(Pin pin, bool on);

private:
    struct PortState {
        uint8_t levels = 0;
        uint8_t driven = 0, drivenHigh = 0;
        uint8_t overridden = 0, overrideHigh = 0;
        uint8_t forcedInput = 0;
        uint8_t forcedOutput = 0;
    };
    uint8_t computeLevels(int port) const;
    void update(int port);
    void pinChanged(Pin pin, bool level);
    void setupExternalInterrupts();
    void externalEdge(int index, bool level);

    Chip &chip_;
    std::array<PortState, mega::kPortCount> ports_{};
    std::vector<Listener> listeners_;
    std::array<std::unique_ptr<InterruptLine>, 3> external_;
    std::array<std::unique_ptr<InterruptLine>, mega::kPortCount> pinChange_;
};

} // namespace ronny::emu

#endif
