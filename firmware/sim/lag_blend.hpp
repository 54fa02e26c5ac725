// The step response of a first-order lag: over a step of dt a value moves
// this fraction of the way to its target, 1 - exp(-dt / tau) exactly, so the
// result does not depend on the step size. The simulator's step never
// changes, so the exponential is computed once per step size, not per step.
#ifndef RONNY_SIM_LAG_BLEND_HPP
#define RONNY_SIM_LAG_BLEND_HPP

#include <cmath>
#include <limits>

namespace ronny::sim {

class LagBlend {
public:
    explicit LagBlend(double timeConstantS) : timeConstantS_(timeConstantS) {}

    double forStep(double dtS)
    {
        if (dtS != dtS_) {
            dtS_ = dtS;
            blend_ = 1.0 - std::exp(-dtS / timeConstantS_);
        }
        return blend_;
    }

private:
    double timeConstantS_;
    double dtS_ = std::numeric_limits<double>::quiet_NaN(); // unequal to every step
    double blend_ = 0.0;
};

} // namespace ronny::sim

#endif
