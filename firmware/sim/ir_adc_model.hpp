// What the IR sensors put on the ADC: the distance a sensor sees, with the
// accuracy 2015 system section 7.1 states as noise, turned into the 10-bit ADC value through
// the very polynomials the sensor unit's tables are generated from
// (ir_polynomial.c, one source for both). The sensor's output follows the
// curve continuously; the ADC rounds it to a whole count.
#ifndef RONNY_SIM_IR_ADC_MODEL_HPP
#define RONNY_SIM_IR_ADC_MODEL_HPP

#include <array>
#include <cstdint>

extern "C" {
#include "core/sensor/ir_distance.h"
}

namespace ronny::sim {

// Standard deviation of the simulated reading: half the stated accuracy
// (5 mm for sensors 1-4, 15 mm for sensor 5), so about 95 % of readings are
// within it.
double irNoiseSigmaMm(ir_model model);

class IrAdcModel {
public:
    IrAdcModel();

    // The ADC value for a true distance: the count whose point of the
    // model's curve is nearest, on the falling branch the sensor has (from
    // ADC 0 to the curve's minimum). Farther than the curve at ADC 0 reads
    // 0; closer than its minimum reads the count past the minimum, which is
    // beyond the table's span (below range).
    uint16_t adcFor(ir_model model, double mm) const;

private:
    struct Model {
        std::array<double, IR_ADC_MAX + 1> mm{}; // 10 P(x) for every count
        uint16_t lastFalling = IR_ADC_MAX;     // the count of the curve's minimum
    };
    Model models_[IR_MODEL_COUNT];
};

} // namespace ronny::sim

#endif
