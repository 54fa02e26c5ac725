#include "emu/analog_comparator.hpp"

namespace ronny::emu {

namespace {
constexpr uint8_t bit(int position) { return static_cast<uint8_t>(1u << position); }
} // namespace

AnalogComparator::AnalogComparator(Chip &chip, std::function<double(int)> adcInput)
    : chip_(chip), adcInput_(std::move(adcInput)),
      line_(std::make_unique<InterruptLine>(chip, mega::vector::kAnalogComp, RegisterBit{mega::kAcsr, mega::kAcie},
                                            RegisterBit{mega::kAcsr, mega::kAci}))
{
    chip_.reg(mega::kAcsr) = 0; // reset value
    chip_.onRead(mega::kAcsr, [this] { return chip_.reg(mega::kAcsr); });
    chip_.onWrite(mega::kAcsr, [this](uint8_t value) {
        uint8_t &acsr = chip_.reg(mega::kAcsr);
        if (value & bit(mega::kAci))
            line_->clear();
        // ACO is read only; ACI is only cleared by writing 1.
        const uint8_t kept = static_cast<uint8_t>(acsr & (bit(mega::kAco) | bit(mega::kAci)));
        acsr = static_cast<uint8_t>((value & ~(bit(mega::kAco) | bit(mega::kAci))) | kept);
        if (value & bit(mega::kAcic))
            chip_.warn("the comparator's input capture (ACIC) is not emulated");
        evaluate();
        line_->refresh();
    });
}

void AnalogComparator::setInputs(double ain0Millivolts, double ain1Millivolts)
{
    ain0_ = ain0Millivolts;
    ain1_ = ain1Millivolts;
    evaluate();
}

void AnalogComparator::evaluate()
{
    uint8_t &acsr = chip_.reg(mega::kAcsr);
    if (acsr & bit(mega::kAcd))
        return; // switched off: the output stays
    const double positive = (acsr & bit(mega::kAcbg)) ? mega::kBandgapMillivolts : ain0_;
    const bool multiplexed = (chip_.reg(mega::kAdcsrb) & bit(mega::kAcme)) && !(chip_.reg(mega::kAdcsra) & bit(mega::kAden));
    const double negative = multiplexed ? adcInput_(chip_.reg(mega::kAdmux) & 7) : ain1_;
    const bool output = positive > negative;
    if (output == output_)
        return;
    output_ = output;
    ++edges_;
    acsr = static_cast<uint8_t>(output ? acsr | bit(mega::kAco) : acsr & ~bit(mega::kAco));
    const int mode = acsr & 3; // 00 toggle, 10 falling, 11 rising
    if (mode == 0 || (mode == 2 && !output) || (mode == 3 && output))
        line_->raise();
}

} // namespace ronny::emu
