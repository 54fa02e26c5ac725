// What the IR sensors put on the ADC: the distance a sensor sees, with the
// seed's stated accuracy as noise, turned into the 10-bit ADC value that the
// sensor unit's lookup table (generated from the seed's polynomials) maps
// back to that distance. Inverting the very table the firmware uses keeps
// the simulated chip and the simulated sensor consistent by construction.
#ifndef RONNY_SIM_IR_ADC_MODEL_HPP
#define RONNY_SIM_IR_ADC_MODEL_HPP

#include <cstdint>
#include <utility>
#include <vector>

extern "C" {
#include "ir_distance.h"
}

namespace ronny::sim {

// Standard deviation of the simulated reading: half the seed's accuracy
// (5 mm for sensors 1-4, 15 mm for sensor 5), so about 95 % of readings are
// within it.
double irNoiseSigmaMm(ir_model model);

class IrAdcModel {
public:
    IrAdcModel();

    // The ADC value for a true distance: one that reads below range when
    // closer than the model's range, above range when farther, else the
    // value whose table distance is nearest.
    uint16_t adcFor(ir_model model, double mm) const;

private:
    struct Model {
        std::vector<std::pair<uint16_t, uint16_t>> byDistance; // (mm, adc), sorted by mm
        uint16_t belowRangeAdc = 0;
        uint16_t aboveRangeAdc = 0;
    };
    Model models_[IR_MODEL_COUNT];
};

} // namespace ronny::sim

#endif
