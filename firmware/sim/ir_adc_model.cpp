#include "ir_adc_model.hpp"

#include <algorithm>
#include <cmath>

namespace ronny::sim {

double irNoiseSigmaMm(ir_model model) { return model == IR_MODEL_LONG ? 7.5 : 2.5; }

IrAdcModel::IrAdcModel()
{
    for (int m = 0; m < IR_MODEL_COUNT; ++m) {
        const auto model = static_cast<ir_model>(m);
        Model &inverse = models_[m];
        bool haveBelow = false, haveAbove = false;
        for (uint16_t adc = 0; adc <= IR_ADC_MAX; ++adc) {
            const uint16_t mm = ir_distance_mm(model, adc);
            if (mm == RONNY_IR_BELOW_RANGE) {
                // The closest "too close" value: the first one past the table.
                if (!haveBelow)
                    inverse.belowRangeAdc = adc;
                haveBelow = true;
            } else if (mm == RONNY_IR_ABOVE_RANGE) {
                inverse.aboveRangeAdc = adc; // the last one before the table
                haveAbove = true;
            } else {
                inverse.byDistance.push_back({mm, adc});
            }
        }
        std::sort(inverse.byDistance.begin(), inverse.byDistance.end());
        // Tables without an out-of-range end: use the nearest extreme instead.
        if (!haveBelow && !inverse.byDistance.empty())
            inverse.belowRangeAdc = inverse.byDistance.front().second;
        if (!haveAbove && !inverse.byDistance.empty())
            inverse.aboveRangeAdc = inverse.byDistance.back().second;
    }
}

uint16_t IrAdcModel::adcFor(ir_model model, double mm) const
{
    const Model &inverse = models_[model];
    if (inverse.byDistance.empty())
        return 0;
    // Outside the range the table has no entry: give what reads as out of range.
    if (mm < inverse.byDistance.front().first - 0.5)
        return inverse.belowRangeAdc;
    if (mm > inverse.byDistance.back().first + 0.5)
        return inverse.aboveRangeAdc;
    const auto rounded = static_cast<uint16_t>(std::lround(std::max(0.0, mm)));
    auto it = std::lower_bound(inverse.byDistance.begin(), inverse.byDistance.end(),
                               std::make_pair(rounded, uint16_t{0}));
    if (it == inverse.byDistance.end())
        return inverse.byDistance.back().second;
    if (it != inverse.byDistance.begin()) {
        const auto previous = std::prev(it);
        if (rounded - previous->first < it->first - rounded)
            return previous->second;
    }
    return it->second;
}

} // namespace ronny::sim
