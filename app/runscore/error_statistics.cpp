#include "runscore/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ronny::runscore {

void ErrorStatistics::add(int errorMm)
{
    ++samples_;
    sumOfSquares_ += static_cast<double>(errorMm) * errorMm;
    peakMm_ = std::max(peakMm_, std::abs(errorMm));
    // A zero is on the line, no side: the crossing is counted when the sign
    // that follows differs from the one before.
    const int sign = (errorMm > 0) - (errorMm < 0);
    if (sign != 0) {
        if (lastSign_ != 0 && sign != lastSign_) {
            ++crossings_;
        }
        lastSign_ = sign;
    }
}

void ErrorStatistics::endStretch(double lengthMm)
{
    lengthMm_ += lengthMm;
    ++stretches_;
    lastSign_ = 0;
}

void ErrorStatistics::merge(const ErrorStatistics &other)
{
    samples_ += other.samples_;
    stretches_ += other.stretches_;
    sumOfSquares_ += other.sumOfSquares_;
    peakMm_ = std::max(peakMm_, other.peakMm_);
    crossings_ += other.crossings_;
    lengthMm_ += other.lengthMm_;
}

double ErrorStatistics::rmsMm() const { return samples_ == 0 ? 0.0 : std::sqrt(sumOfSquares_ / samples_); }

double ErrorStatistics::crossingsPerMetre() const { return lengthMm_ <= 0 ? 0.0 : crossings_ / (lengthMm_ / 1000.0); }

} // namespace ronny::runscore
