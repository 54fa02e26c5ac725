// The ATmega1284P's 10-bit ADC: the input multiplexer (ADC0..7 single
// ended, the 1.1 V bandgap, ground), the reference selection, the prescaled
// ADC clock, 13 clocks per conversion (25 for the first after enabling),
// the sample-and-hold 1.5 clocks (13.5) into it with the channel latched at
// the start, result = floor(Vin * 1024 / Vref), ADLAR, the ADCL/ADCH lock
// (after ADCL is read the result register waits for ADCH), ADSC, ADIF with
// its interrupt, and free running (ADATE with trigger 0).
//
// The board ties AREF to +5 V: selecting any other reference shorts it to
// that supply. The model then converts against AREF and warns, as the
// datasheet forbids it. Not modelled (warned): differential channels,
// auto triggers other than free running.
#ifndef RONNY_EMU_ADC_HPP
#define RONNY_EMU_ADC_HPP

#include <cstdint>
#include <functional>
#include <memory>

#include "emu/chip.hpp"

namespace ronny::emu {

class Adc {
public:
    // Millivolts on ADC0..ADC7 when the sample is taken.
    using Source = std::function<double(int channel)>;

    Adc(Chip &chip, Source source, double arefMillivolts, bool arefDriven);

    int conversions() const { return conversions_; }

private:
    void installRegisters();
    void writeControl(uint8_t value);
    void start();
    void sample(uint64_t generation, uint8_t mux, uint8_t refs);
    void complete(uint64_t generation);
    uint16_t formatted() const;

    Chip &chip_;
    Source source_;
    double arefMillivolts_;
    bool arefDriven_;
    std::unique_ptr<InterruptLine> line_;
    bool first_ = true;
    bool running_ = false;
    uint64_t generation_ = 0;
    uint16_t held_ = 0;    // the sample being converted
    uint16_t result_ = 0;  // the data register
    bool locked_ = false;
    int conversions_ = 0;
};

} // namespace ronny::emu

#endif
