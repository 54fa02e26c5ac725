// The ATmega1284P's analog comparator: AIN0 (PB2) against AIN1 (PB3), or
// the bandgap (ACBG) against an ADC channel (ACME with the ADC off); ACO,
// the flag ACI with its interrupt on toggle, falling or rising output
// (ACIS), ACD. The board sets the two input voltages.
#ifndef RONNY_EMU_ANALOG_COMPARATOR_HPP
#define RONNY_EMU_ANALOG_COMPARATOR_HPP

#include <functional>
#include <memory>

#include "emu/chip.hpp"

namespace ronny::emu {

class AnalogComparator {
public:
    // adcInput: millivolts on ADC0..7, for the multiplexed negative input.
    AnalogComparator(Chip &chip, std::function<double(int)> adcInput);

    void setInputs(double ain0Millivolts, double ain1Millivolts);
    bool output() const { return output_; }
    int edges() const { return edges_; }

private:
    void evaluate();

    Chip &chip_;
    std::function<double(int)> adcInput_;
    std::unique_ptr<InterruptLine> line_;
    double ain0_ = 0.0, ain1_ = 0.0;
    bool output_ = false;
    int edges_ = 0;
};

} // namespace ronny::emu

#endif
