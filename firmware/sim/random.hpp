// The simulator's only source of randomness: SplitMix64, so a seed gives the
// same numbers on every machine and library (std distributions do not).
#ifndef RONNY_SIM_RANDOM_HPP
#define RONNY_SIM_RANDOM_HPP

#include <cstdint>

namespace ronny::sim {

class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}

    uint64_t nextU64();
    // Uniform in [0, bound); 0 when bound is 0.
    uint64_t below(uint64_t bound);
    // Uniform in [0, 1).
    double uniform();
    // Normal with mean 0 and the given standard deviation (Box-Muller).
    double normal(double sigma);

    // An independent stream derived from this one's seed and a label, so
    // adding draws in one part of the world does not shift another's.
    static Random derived(uint64_t seed, uint64_t label);

private:
    uint64_t state_;
    bool hasSpare_ = false;
    double spare_ = 0.0;
};

} // namespace ronny::sim

#endif
