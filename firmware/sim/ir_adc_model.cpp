#include "sim/ir_adc_model.hpp"

#include <algorithm>
#include <cmath>

extern "C" {
#include "core/sensor/ir_polynomial.h"
}

namespace ronny::sim {

double irNoiseSigmaMm(ir_model model) { return model == IR_MODEL_LONG ? 7.5 : 2.5; }

IrAdcModel::IrAdcModel()
{
    for (int m = 0; m < IR_MODEL_COUNT; ++m) {
        Model &curve = models_[m];
        for (unsigned adc = 0; adc <= IR_ADC_MAX; ++adc)
            curve.mm[adc] = 10.0 * ir_polynomial_cm(static_cast<ir_model>(m), adc);
        // The sensor's curve falls from ADC 0; where the fit turns upward
        // again it no longer describes the sensor.
        unsigned adc = 0;
        while (adc < IR_ADC_MAX && curve.mm[adc + 1] < curve.mm[adc])
            ++adc;
        curve.lastFalling = static_cast<uint16_t>(adc);
    }
}

uint16_t IrAdcModel::adcFor(ir_model model, double mm) const
{
    const Model &curve = models_[model];
    const auto begin = curve.mm.begin();
    const auto end = begin + curve.lastFalling + 1;
    if (mm >= curve.mm[0])
        return 0;
    if (mm < curve.mm[curve.lastFalling])
        return static_cast<uint16_t>(std::min<unsigned>(curve.lastFalling + 1u, IR_ADC_MAX));
    // The first count at or below mm on the falling curve, or the one before.
    const auto below = std::lower_bound(begin, end, mm, [](double a, double b) { return a > b; });
    const auto index = static_cast<uint16_t>(below - begin);
    if (index > 0 && curve.mm[index - 1u] - mm < mm - curve.mm[index])
        return static_cast<uint16_t>(index - 1u);
    return index;
}

} // namespace ronny::sim
