// Whole-number arithmetic of the bring-up's results: the calibration holds
// integers, and a ratio of two measured integers is rounded once, half away
// from zero, so the same measurements give the same field everywhere.
#ifndef RONNY_BRINGUP_FIXED_POINT_HPP
#define RONNY_BRINGUP_FIXED_POINT_HPP

#include <cstdint>

namespace ronny::bringup {

// round(numerator / denominator), half away from zero; denominator != 0.
constexpr int64_t roundedRatio(int64_t numerator, int64_t denominator)
{
    if (denominator < 0) {
        numerator = -numerator;
        denominator = -denominator;
    }
    const int64_t half = denominator / 2;
    return numerator >= 0 ? (numerator + half) / denominator : -((-numerator + half) / denominator);
}

} // namespace ronny::bringup

#endif
