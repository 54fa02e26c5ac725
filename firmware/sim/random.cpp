#include "sim/random.hpp"

#include <cmath>

namespace ronny::sim {

uint64_t Random::nextU64()
{
    // SplitMix64 (public-domain constants by Sebastiano Vigna's description).
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint64_t Random::below(uint64_t bound)
{
    if (bound == 0)
        return 0;
    // Rejection keeps the result unbiased.
    const uint64_t limit = UINT64_MAX - UINT64_MAX % bound;
    uint64_t value;
    do {
        value = nextU64();
    } while (value >= limit);
    return value % bound;
}

double Random::uniform() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }

double Random::normal(double sigma)
{
    if (hasSpare_) {
        hasSpare_ = false;
        return spare_ * sigma;
    }
    double u1 = uniform();
    while (u1 <= 0.0)
        u1 = uniform();
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * M_PI * u2;
    spare_ = radius * std::sin(angle);
    hasSpare_ = true;
    return radius * std::cos(angle) * sigma;
}

Random Random::derived(uint64_t seed, uint64_t label)
{
    Random mixer(seed ^ (label * 0xD1B54A32D192ED03ull));
    return Random(mixer.nextU64());
}

} // namespace ronny::sim
