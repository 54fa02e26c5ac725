#include "emu/gpio.hpp"

namespace ronny::emu {

namespace {
constexpr Pin kExternalInterruptPins[3] = {pins::pd(2), pins::pd(3), pins::pb(2)};
constexpr uint8_t bitMask(int bit) { return static_cast<uint8_t>(1u << bit); }
} // namespace

Gpio::Gpio(Chip &chip) : chip_(chip)
{
    // Reset values: every pin an input without pull-up, no interrupt.
    for (int port = 0; port < mega::kPortCount; ++port) {
        chip_.reg(mega::ddrOf(port)) = 0;
        chip_.reg(mega::portOf(port)) = 0;
        chip_.reg(mega::pcmskOf(port)) = 0;
    }
    for (mega::Address address : {mega::kMcucr, mega::kEicra, mega::kEimsk, mega::kEifr, mega::kPcicr, mega::kPcifr})
        chip_.reg(address) = 0;
    for (int port = 0; port < mega::kPortCount; ++port) {
        chip_.onRead(mega::pinOf(port), [this, port] { return computeLevels(port); });
        chip_.onWrite(mega::pinOf(port), [this, port](uint8_t value) {
            chip_.reg(mega::portOf(port)) ^= value; // writing 1 toggles PORT
            update(port);
        });
        for (mega::Address address : {mega::ddrOf(port), mega::portOf(port)}) {
            chip_.onRead(address, [this, address] { return chip_.reg(address); });
            chip_.onWrite(address, [this, address, port](uint8_t value) {
                chip_.reg(address) = value;
                update(port);
            });
        }
        ports_[static_cast<size_t>(port)].levels = computeLevels(port);
    }
    chip_.onRead(mega::kMcucr, [this] { return chip_.reg(mega::kMcucr); });
    chip_.onWrite(mega::kMcucr, [this](uint8_t value) {
        chip_.reg(mega::kMcucr) = value;
        for (int port = 0; port < mega::kPortCount; ++port)
            update(port);
    });
    setupExternalInterrupts();
}

bool Gpio::isOutput(Pin pin) const
{
    const PortState &state = ports_[static_cast<size_t>(pin.port)];
    const uint8_t mask = bitMask(pin.bit);
    return ((chip_.reg(mega::ddrOf(pin.port)) & mask) || (state.forcedOutput & mask)) && !(state.forcedInput & mask);
}

uint8_t Gpio::computeLevels(int port) const
{
    const PortState &state = ports_[static_cast<size_t>(port)];
    const uint8_t ddr = static_cast<uint8_t>((chip_.reg(mega::ddrOf(port)) | state.forcedOutput) & ~state.forcedInput);
    const uint8_t portBits = chip_.reg(mega::portOf(port));
    const bool pullUpsOff = chip_.reg(mega::kMcucr) & bitMask(mega::kMcucrPud);
    // Outputs: PORT, or the peripheral that took the pin over.
    const uint8_t outputs =
        static_cast<uint8_t>((portBits & ~state.overridden) | (state.overrideHigh & state.overridden));
    // Inputs: what drives them, else the pull-up; a floating input reads 0.
    const uint8_t pulled = pullUpsOff ? 0 : portBits;
    const uint8_t inputs = static_cast<uint8_t>((state.drivenHigh & state.driven) | (pulled & ~state.driven));
    return static_cast<uint8_t>((outputs & ddr) | (inputs & ~ddr));
}

bool Gpio::level(Pin pin) const { return (computeLevels(pin.port) >> pin.bit) & 1; }

void Gpio::update(int port)
{
    PortState &state = ports_[static_cast<size_t>(port)];
    const uint8_t now = computeLevels(port);
    const uint8_t changed = static_cast<uint8_t>(now ^ state.levels);
    if (changed == 0)
        return;
    state.levels = now;
    for (int bit = 0; bit < 8; ++bit) {
        if (changed & bitMask(bit))
            pinChanged({port, bit}, (now >> bit) & 1);
    }
}

void Gpio::drive(Pin pin, Drive drive)
{
    PortState &state = ports_[static_cast<size_t>(pin.port)];
    const uint8_t mask = bitMask(pin.bit);
    state.driven = static_cast<uint8_t>(drive == Drive::Floating ? state.driven & ~mask : state.driven | mask);
    state.drivenHigh =
        static_cast<uint8_t>(drive == Drive::High ? state.drivenHigh | mask : state.drivenHigh & ~mask);
    update(pin.port);
}

void Gpio::takeOver(Pin pin, bool active, bool level, bool overridesDirection)
{
    PortState &state = ports_[static_cast<size_t>(pin.port)];
    const uint8_t mask = bitMask(pin.bit);
    const bool forced = active && overridesDirection;
    state.forcedOutput = static_cast<uint8_t>(forced ? state.forcedOutput | mask : state.forcedOutput & ~mask);
    state.overridden = static_cast<uint8_t>(active ? state.overridden | mask : state.overridden & ~mask);
    state.overrideHigh = static_cast<uint8_t>(level ? state.overrideHigh | mask : state.overrideHigh & ~mask);
    update(pin.port);
}

void Gpio::forceInput(Pin pin, bool on)
{
    PortState &state = ports_[static_cast<size_t>(pin.port)];
    const uint8_t mask = bitMask(pin.bit);
    state.forcedInput = static_cast<uint8_t>(on ? state.forcedInput | mask : state.forcedInput & ~mask);
    update(pin.port);
}

void Gpio::pinChanged(Pin pin, bool level)
{
    const uint64_t cycle = chip_.exactCycle();
    for (int index = 0; index < 3; ++index) {
        if (kExternalInterruptPins[index] == pin)
            externalEdge(index, level);
    }
    if ((chip_.reg(mega::pcmskOf(pin.port)) & bitMask(pin.bit)) && (chip_.reg(mega::kPcicr) & bitMask(pin.port)))
        pinChange_[static_cast<size_t>(pin.port)]->raise();
    for (const Listener &listener : listeners_)
        listener(pin, level, cycle);
}

void Gpio::setupExternalInterrupts()
{
    for (int index = 0; index < 3; ++index) {
        external_[static_cast<size_t>(index)] = std::make_unique<InterruptLine>(
            chip_, static_cast<uint8_t>(mega::vector::kInt0 + index), RegisterBit{mega::kEimsk, index},
            RegisterBit{mega::kEifr, index});
    }
    for (int port = 0; port < mega::kPortCount; ++port) {
        pinChange_[static_cast<size_t>(port)] = std::make_unique<InterruptLine>(
            chip_, static_cast<uint8_t>(mega::vector::kPcint0 + port), RegisterBit{mega::kPcicr, port},
            RegisterBit{mega::kPcifr, port});
    }
    auto plain = [this](mega::Address address, std::function<void()> after) {
        chip_.onRead(address, [this, address] { return chip_.reg(address); });
        chip_.onWrite(address, [this, address, after](uint8_t value) {
            chip_.reg(address) = value;
            if (after)
                after();
        });
    };
    plain(mega::kEicra, nullptr);
    for (int port = 0; port < mega::kPortCount; ++port)
        plain(mega::pcmskOf(port), nullptr);
    plain(mega::kEimsk, [this] {
        for (auto &line : external_)
            line->refresh();
    });
    plain(mega::kPcicr, [this] {
        for (auto &line : pinChange_)
            line->refresh();
    });
    // Flags: reads show them, writing 1 clears them.
    auto flags = [this](mega::Address address, auto &lines) {
        chip_.onRead(address, [this, address] { return chip_.reg(address); });
        chip_.onWrite(address, [&lines](uint8_t value) {
            for (size_t index = 0; index < lines.size(); ++index) {
                if (value & bitMask(static_cast<int>(index)))
                    lines[index]->clear();
            }
        });
    };
    flags(mega::kEifr, external_);
    flags(mega::kPcifr, pinChange_);
}

void Gpio::externalEdge(int index, bool level)
{
    const int sense = (chip_.reg(mega::kEicra) >> (2 * index)) & 3;
    // 00 low level, 01 any change, 10 falling, 11 rising edge.
    const bool fires = (sense == 0 && !level) || sense == 1 || (sense == 2 && !level) || (sense == 3 && level);
    if (fires)
        external_[static_cast<size_t>(index)]->raise();
}

} // namespace ronny::emu
