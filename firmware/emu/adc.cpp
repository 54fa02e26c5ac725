#include "emu/adc.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::emu {

namespace {
constexpr uint8_t bit(int position) { return static_cast<uint8_t>(1u << position); }
} // namespace

Adc::Adc(Chip &chip, Source source, double arefMillivolts, bool arefDriven)
    : chip_(chip), source_(std::move(source)), arefMillivolts_(arefMillivolts), arefDriven_(arefDriven),
      line_(std::make_unique<InterruptLine>(chip, mega::vector::kAdc, RegisterBit{mega::kAdcsra, mega::kAdie},
                                            RegisterBit{mega::kAdcsra, mega::kAdif}))
{
    installRegisters();
}

void Adc::installRegisters()
{
    for (mega::Address address : {mega::kAdmux, mega::kAdcsra, mega::kAdcsrb, mega::kDidr0, mega::kDidr1})
        chip_.reg(address) = 0; // reset values
    for (mega::Address address : {mega::kAdmux, mega::kAdcsrb, mega::kDidr0, mega::kDidr1}) {
        chip_.onRead(address, [this, address] { return chip_.reg(address); });
        chip_.onWrite(address, [this, address](uint8_t value) {
            chip_.reg(address) = value;
            if (address == mega::kAdcsrb && (value & 7) != 0 && (chip_.reg(mega::kAdcsra) & bit(mega::kAdate)))
                chip_.warn("ADC auto triggers other than free running are not emulated");
        });
    }
    chip_.onRead(mega::kAdcsra, [this] { return chip_.reg(mega::kAdcsra); });
    chip_.onWrite(mega::kAdcsra, [this](uint8_t value) { writeControl(value); });
    chip_.onRead(mega::kAdcl, [this] {
        locked_ = true;
        return static_cast<uint8_t>(formatted());
    });
    chip_.onRead(mega::kAdch, [this] {
        locked_ = false;
        return static_cast<uint8_t>(formatted() >> 8);
    });
    chip_.onWrite(mega::kAdcl, [](uint8_t) {});
    chip_.onWrite(mega::kAdch, [](uint8_t) {});
}

uint16_t Adc::formatted() const
{
    const bool left = chip_.reg(mega::kAdmux) & bit(mega::kAdlar);
    return left ? static_cast<uint16_t>(result_ << 6) : result_;
}

void Adc::writeControl(uint8_t value)
{
    uint8_t &control = chip_.reg(mega::kAdcsra);
    const bool wasEnabled = control & bit(mega::kAden);
    if (value & bit(mega::kAdif))
        line_->clear(); // written 1: cleared
    // ADIF is not written; ADSC cannot be cleared by writing 0.
    const uint8_t keep = static_cast<uint8_t>(control & (bit(mega::kAdif) | bit(mega::kAdsc)));
    control = static_cast<uint8_t>((value & ~(bit(mega::kAdif) | bit(mega::kAdsc))) | (keep & bit(mega::kAdif)));
    const bool enabled = control & bit(mega::kAden);
    if (!enabled) {
        ++generation_; // switching the ADC off ends a conversion
        running_ = false;
        first_ = true;
        return;
    }
    if (!wasEnabled)
        first_ = true;
    if (running_)
        control |= bit(mega::kAdsc);
    if ((value & bit(mega::kAdsc)) && !running_)
        start();
    line_->refresh();
}

void Adc::start()
{
    static constexpr uint32_t kDivision[8] = {2, 2, 4, 8, 16, 32, 64, 128};
    const uint32_t division = kDivision[chip_.reg(mega::kAdcsra) & 7];
    const uint64_t clocks = first_ ? 25 : 13;
    const uint64_t sampleHalfClocks = first_ ? 27 : 3; // 13.5 and 1.5 ADC clocks
    first_ = false;
    running_ = true;
    chip_.reg(mega::kAdcsra) |= bit(mega::kAdsc);
    const uint64_t begin = chip_.exactCycle();
    const uint64_t generation = ++generation_;
    const uint8_t mux = chip_.reg(mega::kAdmux) & 0x1F;
    const uint8_t refs = static_cast<uint8_t>(chip_.reg(mega::kAdmux) >> mega::kRefs0);
    chip_.at(begin + sampleHalfClocks * division / 2, [this, generation, mux, refs] { sample(generation, mux, refs); });
    chip_.at(begin + clocks * division, [this, generation] { complete(generation); });
}

void Adc::sample(uint64_t generation, uint8_t mux, uint8_t refs)
{
    if (generation != generation_)
        return;
    double reference;
    switch (refs & 3) {
    case 0: reference = arefMillivolts_; break;
    case 1: reference = 5000.0; break; // AVCC
    case 2: reference = 1100.0; break;
    default: reference = 2560.0; break;
    }
    if (arefDriven_ && (refs & 3) != 0) {
        chip_.warn("ADC reference REFS=" + std::to_string(refs & 3) +
                   " selected while the board drives AREF: the datasheet forbids it (the internal "
                   "reference is shorted to AREF)");
        reference = arefMillivolts_;
    }
    double input = 0.0;
    if (mux < 8)
        input = source_(mux);
    else if (mux == 0x1E)
        input = mega::kBandgapMillivolts;
    else if (mux != 0x1F)
        chip_.warn("differential ADC channels are not emulated");
    const double code = std::floor(input * 1024.0 / reference);
    held_ = static_cast<uint16_t>(std::clamp(code, 0.0, 1023.0));
}

void Adc::complete(uint64_t generation)
{
    if (generation != generation_)
        return;
    running_ = false;
    ++conversions_;
    if (!locked_)
        result_ = held_;
    uint8_t &control = chip_.reg(mega::kAdcsra);
    control &= static_cast<uint8_t>(~bit(mega::kAdsc));
    line_->raise();
    const bool freeRunning = (control & bit(mega::kAdate)) && (chip_.reg(mega::kAdcsrb) & 7) == 0;
    if (freeRunning && (control & bit(mega::kAden)))
        start();
}

} // namespace ronny::emu
